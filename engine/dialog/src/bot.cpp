// Loading a bot and answering: the input pipeline of AIML 2.0.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/dialog/bot.h"
#include "toon/base/utf8.h"

#include <pugixml.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "impl.h"
#include "side_files.h"
#include "text.h"

namespace toon::dialog {
namespace fs = std::filesystem;

namespace {

// Reads a bot file into `out`: a regular file of at most `cap` bytes. Returns "" or why not.
// The size is checked before any memory is taken, so a huge or sparse file costs nothing.
std::string readBotFile(const std::string& path, size_t cap, std::string& out) {
  // O_NONBLOCK: a FIFO planted in a bot folder must not block the open; it is refused below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::string("cannot be read: ") + std::strerror(errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return "is not a regular file; skipped";
  }
  if (static_cast<uint64_t>(st.st_size) > cap) {
    ::close(fd);
    return "is " + std::to_string(st.st_size) + " bytes, over the limit of " + std::to_string(cap) +
           " for one bot file; skipped";
  }
  out.resize(static_cast<size_t>(st.st_size));
  size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::string("cannot be read: ") + std::strerror(errno);
      ::close(fd);
      return why;
    }
    if (n == 0) break;  // shrank while read
    done += static_cast<size_t>(n);
  }
  out.resize(done);
  ::close(fd);
  return "";
}

// Why a symlink found in a bot folder may not be read, or "": its target must be a regular file
// inside the folder (`real_root`, canonical), so a planted link cannot read /etc/passwd.
// Entries that are not symlinks are inside already: the walk does not follow linked folders.
std::string linkRefused(const fs::path& p, const fs::path& real_root) {
  std::error_code ec;
  const fs::path real = fs::canonical(p, ec);
  if (ec) return "is a symlink that cannot be resolved; skipped";
  auto r = real_root.begin();
  auto q = real.begin();
  for (; r != real_root.end(); ++r, ++q) {
    if (q == real.end() || *q != *r) return "points outside the bot's folder; refused";
  }
  if (!fs::is_regular_file(real, ec)) return "is not a regular file; skipped";
  return "";
}

// Line numbers of increasing offsets, counted on from the last one asked.
struct LineCounter {
  const std::string& text;
  size_t pos = 0;
  int line = 1;
  int at(ptrdiff_t offset) {
    if (offset < 0) return 0;
    const auto target = std::min(static_cast<size_t>(offset), text.size());
    if (target < pos) {
      pos = 0;
      line = 1;
    }
    line += static_cast<int>(std::count(text.begin() + static_cast<ptrdiff_t>(pos),
                                        text.begin() + static_cast<ptrdiff_t>(target), '\n'));
    pos = target;
    return line;
  }
};

// Whether `p` is FOLDER/learnf.aiml, the file <learnf> writes.
bool isLearnf(const fs::path& p, const std::string& learnf_folder) {
  if (learnf_folder.empty() || p.filename() != "learnf.aiml") return false;
  std::error_code ec;
  return fs::equivalent(p, fs::path(learnf_folder) / "learnf.aiml", ec);
}

// Entries (files and folders) one folder load looks at.
constexpr size_t kMaxFolderEntries = 100000;

int lineOf(const std::string& text, ptrdiff_t offset) {
  if (offset < 0) return 0;
  const auto end = text.begin() + std::min<ptrdiff_t>(offset, static_cast<ptrdiff_t>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

std::string stem(const fs::path& p) {
  return text::lower(p.stem().string());
}

}  // namespace

std::string Bot::Impl::fitWords(std::string_view raw) const {
  // Typographic quotes and dashes fit as the ASCII ones do (’ is dropped as ' is).
  const bool ascii = std::all_of(raw.begin(), raw.end(),
                                 [](char ch) { return static_cast<unsigned char>(ch) < 0x80; });
  const std::string folded = ascii ? std::string() : text::asciiPunctuation(raw);
  const std::string_view s = ascii ? raw : std::string_view(folded);
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x80) {
      // Unicode spaces (a no-break space pasted into a pattern or typed) split words as ' '
      // does; invisible joiners vanish: patterns and input then fit the same way.
      bool blank = false;
      if (const size_t len = text::unicodeSpace(s, i, blank); len > 0) {
        if (blank) out += ' ';
        i += len - 1;
        continue;
      }
      out += ch;
    } else if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) {
      out += ch;
    } else if (ch != '\'') {
      out += ' ';
    }
  }
  return text::collapse(out);
}

std::vector<std::string> Bot::Impl::patternTokens(std::string_view s) const {
  std::vector<std::string> out;
  for (const std::string& w : text::words(s)) {
    if (w.rfind("<set>", 0) == 0 || w == "*" || w == "_" || w == "#" || w == "^") {
      out.push_back(w);
    } else if (w[0] == '$') {
      const std::string rest = fitWords(w.substr(1));
      if (!rest.empty()) out.push_back("$" + text::upper(rest));
    } else {
      for (const std::string& part : text::words(fitWords(w)))
        out.push_back(text::upper(part));
    }
  }
  return out;
}

std::vector<std::string> Bot::Impl::sentences(std::string_view s, bool keep_ends) const {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i < s.size();) {
    size_t hit = 0;
    for (const std::string& sp : splitters) {
      if (!sp.empty() && s.compare(i, sp.size(), sp) == 0) {
        hit = sp.size();
        break;
      }
    }
    if (hit == 0) {
      ++i;
      continue;
    }
    const std::string part = text::collapse(s.substr(start, i - start));
    if (!part.empty()) {
      out.push_back(part);
    } else if (keep_ends && !out.empty()) {
      out.back() += s.substr(i, hit);  // "Really?!", "Wait..." keep every mark
      i += hit;
      start = i;
      continue;
    }
    if (keep_ends && !part.empty()) out.back() += s.substr(i, hit);
    i += hit;
    start = i;
  }
  const std::string last = text::collapse(s.substr(start));
  if (!last.empty()) out.push_back(last);
  return out;
}

void Bot::Impl::loadSideFile(const std::string& path, LoadReport& report) {
  const fs::path p(path);
  const std::string ext = text::lower(p.extension().string());
  const std::string name = stem(p);
  const std::string folder = text::lower(p.parent_path().filename().string());
  std::string data;
  if (std::string why = readBotFile(path, options.limits.file_bytes, data); !why.empty()) {
    report.problems.push_back({path, 0, why});
    return;
  }
  Rows rows;
  const bool json = ext == ".set" || ext == ".map" || ext == ".substitution" ||
                    ext == ".properties" || ext == ".pdefaults";
  if (json) {
    std::string error;
    int line = 0;
    std::optional<Rows> parsed = parseJsonRows(data, error, line);
    if (!parsed) {
      report.problems.push_back({path, line, error + " (a JSON list of lists of strings)"});
      return;
    }
    rows = std::move(*parsed);
  } else {
    const bool subst =
        folder == "config" && (name == "normal" || name == "denormal" || name == "person" ||
                               name == "person2" || name == "gender");
    rows = parseTextRows(data, folder == "sets" ? 's' : subst ? 'u' : 'm');
  }
  ++report.files;
  auto subs_for = [&](const std::string& n) -> Substitutions* {
    if (n == "normal") return &normal;
    if (n == "denormal") return &denormal;
    if (n == "person") return &person;
    if (n == "person2") return &person2;
    if (n == "gender") return &gender;
    return nullptr;
  };
  if (ext == ".set" || (ext == ".txt" && folder == "sets")) {
    WordSet& set = sets[name];
    for (const auto& row : rows) {
      if (row.empty()) continue;
      const std::string phrase = text::upper(fitWords(text::join(row)));
      if (phrase.empty()) continue;
      const std::vector<std::string> words = text::words(phrase);
      set.max_words = std::max(set.max_words, words.size());
      set.first_words.insert(words[0]);
      set.phrases.insert(phrase);
    }
  } else if (ext == ".map" || (ext == ".txt" && folder == "maps")) {
    auto& map = maps[name];
    for (const auto& row : rows) {
      if (row.size() >= 2) map[text::upper(text::collapse(row[0]))] = row[1];
    }
  } else if (Substitutions* subs = subs_for(name); subs != nullptr) {
    const Limits& limits = options.limits;
    bool long_rule = false;
    for (const auto& row : rows) {
      if (row.size() < 2) continue;
      if (row[0].size() > limits.substitution_bytes || row[1].size() > limits.substitution_bytes) {
        long_rule = true;
        continue;
      }
      if (subs->size() >= limits.substitution_rules) {
        report.problems.push_back({path, 0,
                                   "more than " + std::to_string(limits.substitution_rules) + " " +
                                       name + " substitutions (limit); the rest skipped",
                                   true});
        break;
      }
      subs->add(row[0], row[1]);
    }
    if (long_rule)
      report.problems.push_back({path, 0,
                                 "a substitution longer than " +
                                     std::to_string(limits.substitution_bytes) +
                                     " bytes (limit); skipped",
                                 true});
  } else if (ext == ".properties" || (ext == ".txt" && name == "properties")) {
    for (const auto& row : rows) {
      if (row.size() >= 2) properties[text::lower(row[0])] = row[1];
    }
    if (auto it = properties.find("sentence-splitters"); it != properties.end()) {
      splitters.clear();
      for (size_t i = 0; i < it->second.size();) {
        const size_t len = base::utf8::leadLength(static_cast<unsigned char>(it->second[i]));
        splitters.push_back(it->second.substr(i, len));
        i += len;
      }
    }
  } else if (ext == ".pdefaults" || (ext == ".txt" && name == "pdefaults")) {
    for (const auto& row : rows) {
      if (row.size() >= 2) predicate_defaults[text::lower(row[0])] = row[1];
    }
  } else {
    --report.files;
  }
}

namespace {

// A pattern, that or topic element as tokens: words upper case, <set> and <bot> resolved.
std::vector<std::string> patternOf(const pugi::xml_node& el, const Bot::Impl& bot) {
  std::string s;
  for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      s += " ";
      s += c.value();
      s += " ";
    } else if (c.type() == pugi::node_element) {
      const std::string_view name = localName(c.name());
      if (name == "set") {
        // <set>name</set> (AIML 2.0) or <set name="name"/> (program-y).
        const pugi::xml_attribute named = c.attribute("name");
        s += " <set>" + text::lower(text::collapse(named ? named.value() : c.text().get())) + " ";
      } else if (name == "bot") {
        auto it = bot.properties.find(text::lower(c.attribute("name").value()));
        s += " " +
             (it != bot.properties.end() ? bot.fitWords(it->second) : std::string("UNKNOWN")) + " ";
      } else {
        s += " " + std::string(c.text().get()) + " ";
      }
    }
  }
  return bot.patternTokens(s);
}

}  // namespace

void Bot::Impl::loadAiml(const std::string& path, LoadReport& report) {
  std::string data;
  if (std::string why = readBotFile(path, options.limits.file_bytes, data); !why.empty()) {
    report.problems.push_back({path, 0, why});
    return;
  }
  loadAimlText(data, path, report);
}

void Bot::Impl::loadLearnf(LoadReport& report) {
  if (options.learnf_folder.empty() || learnf_loaded) return;
  learnf_loaded = true;
  const std::string path = options.learnf_folder + "/learnf.aiml";
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  std::string data;
  if (std::string why = readBotFile(path, options.limits.file_bytes, data); !why.empty()) {
    report.problems.push_back({path, 0, why});
    return;
  }
  loadAimlText(data, path, report);
  // Keep its categories as written, so the next <learnf> adds to them instead of replacing them.
  pugi::xml_document doc;
  if (!doc.load_buffer(data.data(), data.size(), pugi::parse_default | pugi::parse_ws_pcdata))
    return;
  for (pugi::xml_node cat = doc.document_element().child("category"); cat;
       cat = cat.next_sibling("category")) {
    std::ostringstream xml;
    cat.print(xml, "", pugi::format_raw);
    learnf_categories.push_back(xml.str());
    learnf_bytes += learnf_categories.back().size() + 1;
  }
}

void Bot::Impl::loadAimlText(const std::string& data, const std::string& path, LoadReport& report) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(
      data.data(), data.size(), pugi::parse_default | pugi::parse_ws_pcdata, pugi::encoding_auto);
  if (!parsed) {
    report.problems.push_back(
        {path, lineOf(data, parsed.offset),
         std::string("not well-formed XML: ") + parsed.description() + "; file skipped"});
    return;
  }
  pugi::xml_node root = doc.document_element();
  if (localName(root.name()) != "aiml") {
    report.problems.push_back(
        {path, 1, "the root element is <" + std::string(root.name()) + ">, not <aiml>"});
    return;
  }
  ++report.files;
  LineCounter lines{data};
  auto add = [&](const pugi::xml_node& cat, const std::vector<std::string>& outer_topic) {
    std::vector<std::string> pattern, that, topic = outer_topic;
    pugi::xml_node tmpl;
    bool has_pattern = false;
    for (pugi::xml_node part = cat.first_child(); part; part = part.next_sibling()) {
      if (part.type() != pugi::node_element) continue;
      const std::string_view name = localName(part.name());
      if (name == "pattern") {
        pattern = patternOf(part, *this);
        has_pattern = true;
      } else if (name == "that") {
        that = patternOf(part, *this);
      } else if (name == "topic") {
        topic = patternOf(part, *this);
      } else if (name == "template") {
        tmpl = part;
      }
    }
    const int line = lines.at(cat.offset_debug());
    if (!has_pattern || !tmpl) {
      report.problems.push_back(
          {path, line, "a <category> without <pattern> or <template>; skipped", true});
      return;
    }
    for (const auto* part : {&pattern, &that, &topic}) {
      for (const std::string& t : *part) {
        if (t.rfind("<set>", 0) != 0) continue;
        const std::string set_name = t.substr(5);
        if (set_name == "number" || sets.count(set_name) > 0) continue;
        report.problems.push_back(
            {path, line,
             set_name.empty() ? "a <set> without a name in a pattern: the category can never match"
                              : "the pattern names the set '" + set_name +
                                    "', which is not loaded: the category can never match",
             true});
      }
    }
    std::optional<TNode> tree = templateTree(tmpl, options.limits.template_depth);
    if (!tree) {
      report.problems.push_back({path, line,
                                 "a <template> nests elements deeper than " +
                                     std::to_string(options.limits.template_depth) +
                                     " (limit); category skipped",
                                 true});
      return;
    }
    const int replaced = addCategory(pattern, that, topic, std::move(*tree), path, line);
    if (replaced >= 0) {
      ++report.duplicates;
      report.duplicate_paths.push_back(categories[static_cast<size_t>(replaced)].path + " (" +
                                       path + ":" + std::to_string(line) + ")");
    }
    ++report.categories;
  };
  for (pugi::xml_node el = root.first_child(); el; el = el.next_sibling()) {
    if (el.type() != pugi::node_element) continue;
    const std::string_view name = localName(el.name());
    if (name == "category") {
      add(el, {});
    } else if (name == "topic") {
      std::vector<std::string> topic;
      for (const std::string& w : text::words(fitWords(el.attribute("name").value()))) {
        topic.push_back(text::upper(w));
      }
      for (const std::string& w : text::words(el.attribute("name").value())) {
        if (w == "*" || w == "_" || w == "#" || w == "^") {
          topic.clear();
          for (const std::string& t : text::words(el.attribute("name").value())) {
            topic.push_back(
                t == "*" || t == "_" || t == "#" || t == "^" ? t : text::upper(fitWords(t)));
          }
          break;
        }
      }
      for (pugi::xml_node cat = el.child("category"); cat; cat = cat.next_sibling("category"))
        add(cat, topic);
    }
  }
}

Bot::Bot(Options options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->rng.seed(impl_->options.seed != 0 ? impl_->options.seed : std::random_device{}());
}
Bot::~Bot() = default;
Bot::Bot(Bot&&) noexcept = default;
Bot& Bot::operator=(Bot&&) noexcept = default;

LoadReport Bot::load(const std::string& path) {
  LoadReport report;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    if (fs::exists(path, ec)) {
      impl_->loadAiml(path, report);  // refused there unless a regular file of a bounded size
    } else {
      report.problems.push_back({path, 0, "no such file or folder"});
    }
    return report;
  }
  std::vector<std::string> aiml, side;
  const fs::path real_root = fs::canonical(path, ec);
  size_t bytes = 0, aiml_bytes = 0;
  size_t seen = 0;
  for (auto it = fs::recursive_directory_iterator(
           path, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (++seen > kMaxFolderEntries) {
      report.problems.push_back({path, 0,
                                 "holds more than " + std::to_string(kMaxFolderEntries) +
                                     " entries (limit); the rest was not read"});
      break;
    }
    const std::string ext = text::lower(it->path().extension().string());
    const bool is_aiml = ext == ".aiml";
    const bool is_side = ext == ".set" || ext == ".map" || ext == ".substitution" ||
                         ext == ".properties" || ext == ".pdefaults" || ext == ".txt";
    if (!is_aiml && !is_side) continue;
    const std::string file = it->path().string();
    if (it->is_symlink(ec)) {
      if (std::string why = linkRefused(it->path(), real_root); !why.empty()) {
        report.problems.push_back({file, 0, why});
        continue;
      }
    } else if (it->is_directory(ec)) {
      continue;
    } else if (!it->is_regular_file(ec)) {
      report.problems.push_back({file, 0, "is not a regular file; skipped"});
      continue;
    }
    const size_t size = static_cast<size_t>(fs::file_size(it->path(), ec));
    if (ec) continue;
    if (size > impl_->options.limits.file_bytes) {
      report.problems.push_back({file, 0,
                                 "is " + std::to_string(size) + " bytes, over the limit of " +
                                     std::to_string(impl_->options.limits.file_bytes) +
                                     " for one bot file; skipped"});
      continue;
    }
    if (bytes + size > impl_->options.limits.bot_bytes) {
      report.problems.push_back({file, 0,
                                 "the bot's files pass " +
                                     std::to_string(impl_->options.limits.bot_bytes) +
                                     " bytes in all (limit); skipped"});
      continue;
    }
    if (is_aiml && isLearnf(it->path(), impl_->options.learnf_folder)) continue;  // loaded last
    bytes += size;
    if (is_aiml) aiml_bytes += size;
    (is_aiml ? aiml : side).push_back(file);
  }
  std::sort(aiml.begin(), aiml.end());
  std::sort(side.begin(), side.end());
  // Room for the graph, from the AIML's size (ALICE's 11.5 MB: 99,500 categories, 612,000 nodes,
  // 400,000 edges), so that the node array is not moved while it grows; the files' sizes are
  // capped above, so this reserves a bounded amount.
  impl_->edges.reserve(impl_->edges.size() + aiml_bytes / 25);
  impl_->word_ids.reserve(impl_->word_ids.size() + aiml_bytes / 250);
  impl_->nodes.reserve(impl_->nodes.size() + aiml_bytes / 16);
  impl_->categories.reserve(impl_->categories.size() + aiml_bytes / 100);
  // Side files first: patterns read bot properties and sets.
  for (const std::string& f : side)
    impl_->loadSideFile(f, report);
  for (const std::string& f : aiml)
    impl_->loadAiml(f, report);
  if (aiml.empty()) report.problems.push_back({path, 0, "holds no .aiml files"});
  impl_->loadLearnf(report);  // last: what the bot learned replaces what it was written with
  return report;
}

LoadReport Bot::loadText(std::string_view aiml, const std::string& name) {
  LoadReport report;
  impl_->loadAimlText(std::string(aiml), name, report);
  return report;
}

void Bot::forgetSession(Session& session) {
  for (const uint64_t id : session.learned)
    impl_->forget(id);
  impl_->freeForgotten();
  session.learned.clear();
}

Reply Bot::respond(Session& session, std::string_view input) {
  Impl& b = *impl_;
  Reply reply;
  Eval ev{b, session, reply};
  // Typographic punctuation first, so that the normal substitutions (what’s → what is) apply.
  std::string in = text::asciiPunctuation(text::sanitised(input));
  // Quotes and brackets part words and carry nothing for matching: "“what's up”" is what's up.
  for (char& c : in) {
    if (c == '"' || c == '(' || c == ')' || c == '[' || c == ']' || c == '{' || c == '}') c = ' ';
  }
  if (in.size() > b.options.limits.input_bytes) {
    in = std::string(base::utf8::cut(in, b.options.limits.input_bytes));
    reply.notices.push_back("input longer than " + std::to_string(b.options.limits.input_bytes) +
                            " bytes; the rest was ignored (limit)");
  }
  const size_t keep = b.options.limits.history;
  session.requests.push_front(text::collapse(in));
  if (session.requests.size() > keep) session.requests.pop_back();
  // A line of several sentences is one thought: each sentence is answered, but an answer from a
  // catch-all category (pattern *, any <that>) is dropped when another sentence has a real one,
  // and a category or a text that answers twice is said once.
  struct Part {
    std::string text;
    int category = -1;
    bool catch_all = false;
  };
  std::vector<Part> parts;
  size_t bytes = 0;
  for (const std::string& sentence : b.sentences(b.normal.apply(in))) {
    const std::string fitted = b.fitWords(sentence);
    if (fitted.empty()) continue;
    session.inputs.push_front(fitted);
    if (session.inputs.size() > keep) session.inputs.pop_back();
    ev.top_category = -1;
    std::string answer_text = text::collapse(answer(ev, fitted, 0));
    if (!answer_text.empty()) {
      const int cat = ev.top_category;
      const bool catch_all = cat >= 0 && b.categories[static_cast<size_t>(cat)].path.rfind(
                                             "* <THAT> * <TOPIC> ", 0) == 0;
      bytes += answer_text.size() + 1;
      parts.push_back({std::move(answer_text), cat, catch_all});
    }
    if (bytes > b.options.limits.reply_bytes || ev.stopped) break;  // cut below
  }
  const bool any_real =
      std::any_of(parts.begin(), parts.end(), [](const Part& p) { return !p.catch_all; });
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    if (p.catch_all && any_real) continue;
    const bool again =
        std::any_of(parts.begin(), parts.begin() + static_cast<ptrdiff_t>(i), [&](const Part& q) {
          return (!q.catch_all || !any_real) &&
                 (q.text == p.text || (q.category == p.category && p.category >= 0));
        });
    if (again) continue;
    out += (out.empty() ? "" : " ") + p.text;
  }
  reply.text = text::collapse(out);
  if (reply.text.size() > b.options.limits.reply_bytes) {
    reply.text = std::string(base::utf8::cut(reply.text, b.options.limits.reply_bytes));
    reply.notices.push_back("reply longer than " + std::to_string(b.options.limits.reply_bytes) +
                            " bytes; cut (limit)");
  }
  b.freeForgotten();
  session.responses.push_front(reply.text);
  session.reply_sentences.push_front(b.sentences(reply.text, true));
  if (session.responses.size() > keep) session.responses.pop_back();
  if (session.reply_sentences.size() > keep) session.reply_sentences.pop_back();
  return reply;
}

size_t Bot::categoryCount() const {
  return impl_->live_categories;
}

std::optional<std::string> Bot::property(const std::string& name) const {
  auto it = impl_->properties.find(text::lower(name));
  if (it == impl_->properties.end()) return std::nullopt;
  return it->second;
}

}  // namespace toon::dialog
