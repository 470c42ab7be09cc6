#include "text_scanner.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace mfem::mesh {
namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f' || c == '\0';
}

std::string quoted(std::string_view tok) {
  constexpr std::size_t kShown = 40;  // keep messages readable for garbage tokens
  std::string s(tok.substr(0, kShown));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + s + (tok.size() > kShown ? "...'" : "'");
}

}  // namespace

void throwAt(const std::string& file, std::size_t line, const std::string& reason) {
  throw MeshError(file + ":" + std::to_string(line) + ": " + reason);
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

TextScanner::TextScanner(std::string_view text, std::string file, char comment, std::size_t firstLine)
    : text_(text), file_(std::move(file)), comment_(comment), line_(firstLine) {}

void TextScanner::skipSpaceAndComments() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (isSpace(c)) {
      ++pos_;
    } else if (comment_ != 0 && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      return;
    }
  }
}

std::optional<std::string_view> TextScanner::tryToken() {
  skipSpaceAndComments();
  if (pos_ >= text_.size()) {
    tokenLine_ = line_;
    return std::nullopt;
  }
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !isSpace(text_[pos_]) && !(comment_ != 0 && text_[pos_] == comment_)) {
    if (pos_ - start >= kMaxTokenBytes) {
      tokenLine_ = line_;
      fail("token longer than " + std::to_string(kMaxTokenBytes) + " bytes");
    }
    ++pos_;
  }
  tokenLine_ = line_;
  return text_.substr(start, pos_ - start);
}

std::string_view TextScanner::token(std::string_view what) {
  const auto tok = tryToken();
  if (!tok) fail("unexpected end of file (truncated?), expected " + std::string(what));
  return *tok;
}

void TextScanner::expect(std::string_view keyword) {
  const std::string_view tok = token(keyword);
  if (tok != keyword) fail("expected '" + std::string(keyword) + "' but found " + quoted(tok));
}

std::size_t TextScanner::parseCount(std::string_view tok, std::string_view what) const {
  const std::int64_t n = parseInteger(tok, what);
  if (n < 0) fail("negative " + std::string(what) + " " + std::to_string(n));
  return static_cast<std::size_t>(n);
}

std::size_t TextScanner::count(std::string_view what, std::size_t minBytesEach) {
  const std::size_t n = parseCount(token(what), what);
  checkCount(n, minBytesEach, what);
  return n;
}

void TextScanner::checkCount(std::uint64_t n, std::size_t minBytesEach, std::string_view what) const {
  const std::uint64_t left = remaining();
  if (minBytesEach > 0 && n > left / minBytesEach)
    fail("the header claims " + std::to_string(n) + " " + std::string(what) + " but only " +
         std::to_string(left) + " bytes follow (at least " + std::to_string(minBytesEach) +
         " needed for each): wrong count or truncated file");
}

bool TextScanner::nextLine(std::string_view& out) {
  while (pos_ < text_.size()) {
    const std::size_t start = pos_;
    const std::size_t window = std::min(text_.size() - start, kMaxLineBytes + 1);
    const void* nl = std::memchr(text_.data() + start, '\n', window);
    const std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data())
                               : start + window;
    tokenLine_ = line_;
    if (end - start > kMaxLineBytes) fail("line longer than " + std::to_string(kMaxLineBytes) + " bytes");
    pos_ = nl ? end + 1 : end;
    if (nl) ++line_;
    std::string_view l = text_.substr(start, end - start);
    if (comment_ != 0) l = l.substr(0, std::min(l.find(comment_), l.size()));
    std::size_t b = 0;
    while (b < l.size() && isSpace(l[b])) ++b;
    std::size_t e = l.size();
    while (e > b && isSpace(l[e - 1])) --e;
    if (e > b) {
      out = l.substr(b, e - b);
      return true;
    }
  }
  tokenLine_ = line_;
  return false;
}

std::string_view TextScanner::line(std::string_view what) {
  std::string_view l;
  if (!nextLine(l)) fail("unexpected end of file (truncated?), expected " + std::string(what));
  return l;
}

double TextScanner::parseReal(std::string_view tok, std::string_view what) const {
  std::string_view t = tok;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) fail(std::string(what) + " " + quoted(tok) + " is out of range");
  if (ec != std::errc() || end != t.data() + t.size() || t.empty())
    fail("expected a number for " + std::string(what) + ", found " + quoted(tok));
  if (!std::isfinite(v)) fail("non-finite " + std::string(what) + " " + quoted(tok));
  return v;
}

std::int64_t TextScanner::parseInteger(std::string_view tok, std::string_view what) const {
  std::string_view t = tok;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) fail(std::string(what) + " " + quoted(tok) + " is out of range");
  if (ec != std::errc() || end != t.data() + t.size() || t.empty())
    fail("expected an integer for " + std::string(what) + ", found " + quoted(tok));
  return v;
}

void TextScanner::advanceTo(std::size_t p) {
  if (p > text_.size()) p = text_.size();
  for (; pos_ < p; ++pos_)
    if (text_[pos_] == '\n') ++line_;
}

void TextScanner::skipRestOfLine() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
}

}  // namespace mfem::mesh
