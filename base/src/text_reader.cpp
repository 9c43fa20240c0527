// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/text_reader.h"

#include <sys/stat.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include "toon/base/float_chars.h"

namespace toon::base::text {

namespace {
constexpr size_t kChunkBytes = 1 << 20;
}

LineSource::LineSource(std::string_view text, std::string_view file)
    : file_(file),
      begin_(text.data()),
      end_(text.data() + text.size()),
      eof_(true),
      size_hint_(text.size()) {}

LineSource::LineSource(std::FILE* stream, std::string_view file)
    : file_(file), stream_(stream), buffer_(kChunkBytes + kMaxLineBytes + 1) {
  begin_ = end_ = buffer_.data();
  struct stat st;
  if (::fstat(::fileno(stream), &st) == 0 && S_ISREG(st.st_mode)) {
    size_hint_ = static_cast<size_t>(st.st_size);
  }
}

bool LineSource::refill() {
  if (eof_) return false;
  // Move the unread tail to the front, then read behind it.
  const size_t kept = static_cast<size_t>(end_ - begin_);
  std::memmove(buffer_.data(), begin_, kept);
  begin_ = buffer_.data();
  end_ = begin_ + kept;
  const size_t room = buffer_.size() - kept;
  const size_t n = std::fread(buffer_.data() + kept, 1, room, stream_);
  end_ += n;
  if (n < room) {
    if (std::ferror(stream_)) {
      error_ =
          Error{file_, line_number_ + 1, 0, std::string("read failed: ") + std::strerror(errno)};
      return false;
    }
    eof_ = true;
  }
  return n > 0;
}

std::optional<std::string_view> LineSource::next() {
  if (error_) return std::nullopt;
  for (;;) {
    const size_t avail = static_cast<size_t>(end_ - begin_);
    const void* nl = std::memchr(begin_, '\n', std::min(avail, kMaxLineBytes + 1));
    if (nl != nullptr || avail > kMaxLineBytes || eof_) {
      if (nl == nullptr && avail > kMaxLineBytes) {
        error_ = Error{file_, line_number_ + 1, static_cast<int>(kMaxLineBytes) + 1,
                       "line is longer than " + std::to_string(kMaxLineBytes) +
                           " bytes; this is not a FAP text file"};
        return std::nullopt;
      }
      if (nl == nullptr && avail == 0) return std::nullopt;  // end of input
      const char* stop = nl != nullptr ? static_cast<const char*>(nl) : end_;
      std::string_view line(begin_, static_cast<size_t>(stop - begin_));
      begin_ = nl != nullptr ? stop + 1 : end_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_number_;
      return line;
    }
    if (!refill() && error_) return std::nullopt;
  }
}

std::string_view Tokens::next() {
  while (pos_ < line_.size() && isBlank(line_[pos_]))
    ++pos_;
  token_start_ = pos_;
  if (pos_ >= line_.size()) return {};
  if (line_[pos_] == '#') {
    std::string_view rest = line_.substr(pos_ + 1);
    while (!rest.empty() && isBlank(rest.front()))
      rest.remove_prefix(1);
    while (!rest.empty() && isBlank(rest.back()))
      rest.remove_suffix(1);
    comment_ = rest;
    pos_ = line_.size();
    return {};
  }
  const size_t start = pos_;
  while (pos_ < line_.size() && !isBlank(line_[pos_]))
    ++pos_;
  return line_.substr(start, pos_ - start);
}

bool isEmptyOrComment(std::string_view line) {
  for (char c : line) {
    if (isBlank(c)) continue;
    return c == '#';
  }
  return true;
}

std::optional<int64_t> parseInteger(std::string_view token) {
  if (token.empty()) return std::nullopt;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+' && token.size() > 1 && begin[1] != '-') ++begin;
  int64_t v = 0;
  auto [p, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || p != end) return std::nullopt;
  return v;
}

std::optional<double> parseNumber(std::string_view token) {
  if (token.empty()) return std::nullopt;
  double v = 0;
  auto [p, ec] = fromCharsFixed(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::string quoted(std::string_view token) {
  constexpr size_t kShown = 24;
  std::string out = "'";
  for (size_t i = 0; i < token.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > kShown) out += "...";
  return out + "'";
}

}  // namespace toon::base::text
