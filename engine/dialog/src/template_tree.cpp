// Templates read into trees once at load: the evaluator walks these, never the XML.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <pugixml.hpp>

#include <array>
#include <cstring>

#include "impl.h"

namespace toon::dialog {
namespace {

struct TagName {
  const char* name;
  Tag tag;
};

constexpr std::array<TagName, 50> kTags = {{
    {"star", Tag::star},
    {"thatstar", Tag::thatstar},
    {"topicstar", Tag::topicstar},
    {"srai", Tag::srai},
    {"sr", Tag::sr},
    {"get", Tag::get},
    {"set", Tag::set},
    {"think", Tag::think},
    {"random", Tag::random},
    {"li", Tag::li},
    {"condition", Tag::condition},
    {"loop", Tag::loop},
    {"person", Tag::person},
    {"person2", Tag::person2},
    {"gender", Tag::gender},
    {"formal", Tag::formal},
    {"uppercase", Tag::uppercase},
    {"lowercase", Tag::lowercase},
    {"sentence", Tag::sentence},
    {"explode", Tag::explode},
    {"normalize", Tag::normalize},
    {"denormalize", Tag::denormalize},
    {"first", Tag::first},
    {"rest", Tag::rest},
    {"date", Tag::date},
    {"interval", Tag::interval},
    {"size", Tag::size},
    {"version", Tag::version},
    {"id", Tag::id},
    {"input", Tag::input},
    {"request", Tag::request},
    {"response", Tag::response},
    {"that", Tag::that},
    {"map", Tag::map},
    {"bot", Tag::bot},
    {"learn", Tag::learn},
    {"learnf", Tag::learnf},
    {"eval", Tag::eval},
    {"oob", Tag::oob},
    {"system", Tag::refused},
    {"javascript", Tag::refused},
    {"sraix", Tag::refused},
    {"vocabulary", Tag::vocabulary},
    {"program", Tag::program},
    {"gossip", Tag::gossip},
    {"category", Tag::category},
    {"pattern", Tag::pattern},
    {"template", Tag::template_},
    {"topic", Tag::topic},
    {"condition", Tag::condition},
}};

// Names that, written as a child element, are an attribute of their parent (AIML 2.0).
bool isAttributeName(std::string_view n) {
  static constexpr const char* kNames[] = {"name",   "var",     "value",  "index",
                                           "format", "jformat", "locale", "timezone",
                                           "style",  "from",    "to",     "default"};
  for (const char* k : kNames) {
    if (n == k) return true;
  }
  return false;
}

bool takesAttributes(Tag t) {
  switch (t) {
    case Tag::star:
    case Tag::thatstar:
    case Tag::topicstar:
    case Tag::get:
    case Tag::set:
    case Tag::li:
    case Tag::condition:
    case Tag::date:
    case Tag::interval:
    case Tag::map:
    case Tag::bot:
    case Tag::that:
    case Tag::input:
    case Tag::request:
    case Tag::response:
      return true;
    default:
      return false;
  }
}

Tag tagOf(std::string_view name) {
  for (const TagName& t : kTags) {
    if (name == t.name) return t.tag;
  }
  return Tag::unknown;
}

// How deep the tree may still go; a deeper element sets `too_deep` and is left out, so the
// recursion below never goes past the cap.
struct Depth {
  int left;
  bool too_deep = false;
};

TNode tree(const pugi::xml_node& n, Depth& depth);

std::vector<TNode> children(const pugi::xml_node& element, TNode* owner, Depth& depth) {
  std::vector<TNode> out;
  if (depth.left <= 0) {
    if (element.first_child()) depth.too_deep = true;
    return out;
  }
  --depth.left;
  for (pugi::xml_node c = element.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      TNode t;
      t.tag = Tag::text;
      t.text = c.value();
      if (!out.empty() && out.back().tag == Tag::text) {
        out.back().text += t.text;
      } else {
        out.push_back(std::move(t));
      }
      continue;
    }
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = localName(c.name());
    // In elements that take attributes, <name>…</name> is one (AIML 2.0).
    if (owner != nullptr && takesAttributes(owner->tag) && isAttributeName(name)) {
      Attr a;
      a.name = std::string(name);
      a.dynamic = true;
      a.nodes = children(c, nullptr, depth);
      owner->attrs.push_back(std::move(a));
      continue;
    }
    out.push_back(tree(c, depth));
  }
  ++depth.left;
  return out;
}

TNode tree(const pugi::xml_node& n, Depth& depth) {
  TNode t;
  const std::string_view name = localName(n.name());
  t.tag = tagOf(name);
  if (t.tag == Tag::unknown || t.tag == Tag::refused) t.text = std::string(name);
  for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) {
    t.attrs.push_back(Attr{std::string(localName(a.name())), a.value(), {}, false});
  }
  t.children = children(n, &t, depth);
  return t;
}

}  // namespace

std::string xmlEscaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        // XML 1.0 allows no control characters but tab, newline and return.
        if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\t' || ch == '\n' || ch == '\r')
          out += ch;
    }
  }
  return out;
}

std::string aimlText(const TNode& n) {
  if (n.tag == Tag::text) return xmlEscaped(n.text);
  std::string_view name = n.text;  // unknown and refused elements keep their own names
  if (n.tag != Tag::unknown && n.tag != Tag::refused) {
    for (const TagName& t : kTags) {
      if (t.tag == n.tag) {
        name = t.name;
        break;
      }
    }
  }
  std::string out = "<" + std::string(name);
  for (const Attr& a : n.attrs) {
    if (!a.dynamic) out += " " + a.name + "=\"" + xmlEscaped(a.literal) + "\"";
  }
  std::string inner;
  for (const Attr& a : n.attrs) {
    if (!a.dynamic) continue;
    inner += "<" + a.name + ">";
    for (const TNode& ch : a.nodes)
      inner += aimlText(ch);
    inner += "</" + a.name + ">";
  }
  for (const TNode& ch : n.children)
    inner += aimlText(ch);
  if (inner.empty()) return out + "/>";
  return out + ">" + inner + "</" + std::string(name) + ">";
}

std::optional<TNode> templateTree(const pugi::xml_node& element, int max_depth) {
  Depth depth{max_depth};
  TNode t;
  t.tag = Tag::template_;
  t.children = children(element, &t, depth);
  if (depth.too_deep) return std::nullopt;
  return t;
}

}  // namespace toon::dialog
