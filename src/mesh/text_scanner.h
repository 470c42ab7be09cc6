#pragma once
// TextScanner: bounds-checked tokenizer over a whole file held in memory, for every text reader.
// It tracks line numbers so that each failure can be reported as "file:line: reason".
// Numbers are parsed with std::from_chars (no locale, no exceptions, no UB on overflow); a token
// that is not entirely a number, a non-finite real, an over-long token or line, or a count that
// cannot fit in the bytes left in the file all throw MeshError.
#include "tet_mesh.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mfem::mesh {

// Throws MeshError("file:line: reason").
[[noreturn]] void throwAt(const std::string& file, std::size_t line, const std::string& reason);

// Splits a line into whitespace-separated fields (space, tab, CR, NUL count as whitespace).
std::vector<std::string_view> splitFields(std::string_view line);

class TextScanner {
 public:
  static constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;  // longer lines are refused
  static constexpr std::size_t kMaxTokenBytes = 4096;                 // longer tokens are refused

  // comment: the character that starts a comment running to the end of the line, or 0 for none.
  // firstLine: the file line the text starts on (for text embedded in a larger file).
  TextScanner(std::string_view text, std::string file, char comment = '#', std::size_t firstLine = 1);

  // Token mode: the next whitespace-separated token, comments skipped.
  std::optional<std::string_view> tryToken();
  std::string_view token(std::string_view what);  // throws "unexpected end of file, expected <what>"
  double real(std::string_view what) { return parseReal(token(what), what); }
  std::int64_t integer(std::string_view what) { return parseInteger(token(what), what); }
  // A non-negative count of records, each needing at least minBytesEach bytes of what is left.
  std::size_t count(std::string_view what, std::size_t minBytesEach);
  void expect(std::string_view keyword);  // next token must equal keyword

  // Line mode: the next line holding anything but whitespace and comments, comment stripped.
  bool nextLine(std::string_view& out);
  std::string_view line(std::string_view what);  // as nextLine, throws at end of file

  double parseReal(std::string_view tok, std::string_view what) const;
  std::int64_t parseInteger(std::string_view tok, std::string_view what) const;
  // A header count: an integer >= 0 (throws "negative <what> <n>" otherwise).
  std::size_t parseCount(std::string_view tok, std::string_view what) const;
  // Throws unless count records of minBytesEach bytes fit in the rest of the file.
  void checkCount(std::uint64_t count, std::size_t minBytesEach, std::string_view what) const;

  std::size_t lineNumber() const { return tokenLine_; }  // line of the last token or line returned
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return text_.size() - pos_; }
  std::string_view text() const { return text_; }
  // Moves to byte p (>= pos()), counting the newlines passed over (used around binary blocks).
  void advanceTo(std::size_t p);
  void skipRestOfLine();  // up to and including the next '\n'
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& reason) const { throwAt(file_, tokenLine_, reason); }

 private:
  void skipSpaceAndComments();

  std::string_view text_;
  std::string file_;
  char comment_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;       // line at pos_
  std::size_t tokenLine_ = 0;  // line of the last token returned
};

}  // namespace mfem::mesh
