// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_INPUT_TEXT_H
#define CGAL_QD_INTERNAL_INPUT_TEXT_H

/// \file internal/input_text.h
/// Checks every reader makes on the raw bytes of a file before parsing it: the
/// UTF-8 byte-order mark, and element counts in headers (OFF, PLY, binary STL)
/// compared with what the file can hold. A header that claims a billion
/// vertices over a few lines must be refused at once, not trusted with an
/// allocation or a billion-step loop.

#include <CGAL_QD/exceptions.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <locale>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// Removes a leading UTF-8 byte-order mark (Windows editors write one); returns
/// whether there was one.
inline bool strip_utf8_bom(std::string& text)
{
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    text.erase(0, 3);
    return true;
  }
  return false;
}

/// Reads a whole file as bytes. Throws `invalid_input` naming `path` if it
/// cannot be opened or read.
inline std::string read_file_bytes(const std::string& path)
{
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw invalid_input("cannot open '" + path + "'");
  std::string bytes;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.append(buf, n);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw invalid_input("'" + path + "': read error");
  return bytes;
}

/// `count * min_bytes` would not fit in `available` bytes (no overflow).
inline bool count_exceeds(unsigned long long count, unsigned long long min_bytes, std::size_t available)
{
  return min_bytes != 0 && count > static_cast<unsigned long long>(available) / min_bytes;
}

inline std::string absurd_count_message(const std::string& name, const std::string& format,
                                        const std::string& what, const std::string& count, std::size_t bytes)
{
  return "'" + name + "': the " + format + " header claims " + count + " " + what + ", but the file has only " +
         std::to_string(bytes) + " bytes of data after the header; the header is wrong or the file truncated";
}

/// A tiny tokenizer over a header: whitespace-separated words, '#' comments to
/// the end of the line (OFF).
struct Header_scanner {
  const std::string& s;
  std::size_t pos = 0;
  bool comments = true;

  bool next(std::string& tok)
  {
    for (;;) {
      while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
      if (comments && pos < s.size() && s[pos] == '#') {
        while (pos < s.size() && s[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    const std::size_t start = pos;
    while (pos < s.size() && !std::isspace(static_cast<unsigned char>(s[pos])) && !(comments && s[pos] == '#')) ++pos;
    tok = s.substr(start, pos - start);
    return !tok.empty();
  }
};

/// Parses a whole token as an unsigned count; false if it is not one. A count
/// too large for 64 bits is reported as `overflow`.
inline bool parse_count(const std::string& tok, unsigned long long& n, bool& overflow)
{
  overflow = false;
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), n);
  if (r.ec == std::errc::result_out_of_range && r.ptr == tok.data() + tok.size()) {
    overflow = true;
    return true;
  }
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

/// OFF: "[ST][C][N][4][n]OFF [BINARY] [dim] nv nf ne". Each vertex needs at
/// least two coordinates of two bytes (a digit and a separator, or half a
/// float), each face at least two bytes. Headers this does not understand are
/// left to CGAL's reader.
/// Binary OFF: after the keyword "BINARY" (and the rest of its line, as CGAL
/// reads it), big-endian int32 counts: [dim] nv nf ne. Each vertex takes at least
/// 12 bytes (three floats), each face 4 (its corner count). CGAL takes a negative
/// vertex count for 2^64 - |n| and doubles the edge count in an int, so both are
/// refused here (fuzz_mesh).
inline void check_binary_off_counts(const std::string& text, std::size_t pos, bool dimension, const std::string& name)
{
  while (pos < text.size() && text[pos] != '\n') ++pos; // CGAL skips the rest of the BINARY line
  ++pos;
  auto int32 = [&](long long& v) {
    if (pos + 4 > text.size()) return false;
    const auto b = [&](std::size_t k) { return std::uint32_t(static_cast<unsigned char>(text[pos + k])); };
    v = static_cast<std::int32_t>((b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3));
    pos += 4;
    return true;
  };
  long long nv = 0, nf = 0, ne = 0;
  if (dimension && !int32(nv)) return;
  if (!int32(nv) || !int32(nf)) return; // too short: CGAL's reader fails on its own
  const bool have_ne = int32(ne);
  const std::size_t body = text.size() - (std::min)(pos, text.size());
  if (nv < 0 || count_exceeds(static_cast<unsigned long long>(nv), 12, body))
    throw invalid_input(absurd_count_message(name, "binary OFF", "vertices", std::to_string(nv), body));
  if (nf < 0 || count_exceeds(static_cast<unsigned long long>(nf), 4, body))
    throw invalid_input(absurd_count_message(name, "binary OFF", "faces", std::to_string(nf), body));
  if (have_ne && (ne < -(1ll << 30) || ne >= (1ll << 30)))
    throw invalid_input(absurd_count_message(name, "binary OFF", "edges", std::to_string(ne), body));
}

/// A token of a file as a message can show it: at most `max` bytes, the bytes that
/// are not printable ASCII (a NUL would end the message) as \xHH.
inline std::string printable(const std::string& tok, std::size_t max = 40)
{
  std::string out;
  for (std::size_t i = 0; i < tok.size() && i < max; ++i) {
    const unsigned char b = static_cast<unsigned char>(tok[i]);
    if (b >= 0x20 && b < 0x7f) {
      out += char(b);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", b);
      out += hex;
    }
  }
  if (tok.size() > max) out += "...";
  return out;
}

/// ASCII OFF faces: CGAL reads a face line's numbers as doubles and casts the
/// vertex count and the indices to size_t, which is undefined beyond its range
/// (UBSan, fuzz_mesh: "3 4e19 0 1"). Its reader takes each vertex and each face
/// from the next line that is not blank or a comment; the same walk here refuses
/// such a number before CGAL casts it. A body that ends early is left to CGAL.
inline void check_off_face_entries(const std::string& text, std::size_t pos, unsigned long long nv,
                                   unsigned long long nf, const std::string& name)
{
  std::size_t p = text.find('\n', (std::min)(pos, text.size())); // the rest of the counts line
  auto next_line = [&](std::string& line) {
    for (;;) { // bounded: p only grows
      while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
      if (p >= text.size()) return false;
      std::size_t eol = text.find('\n', p);
      if (eol == std::string::npos) eol = text.size();
      const bool comment = text[p] == '#';
      line.assign(text, p, eol - p);
      p = eol;
      if (!comment) return true;
    }
  };
  if (p == std::string::npos) return;
  std::string line;
  for (unsigned long long v = 0; v < nv; ++v)
    if (!next_line(line)) return;
  const double beyond = 18446744073709551616.0; // 2^64
  for (unsigned long long f = 0; f < nf; ++f) {
    if (!next_line(line)) return;
    line = line.substr(0, line.find('#'));
    std::istringstream in(line);
    in.imbue(std::locale::classic());
    double d = 0, size = -1;
    for (unsigned long long k = 0; in >> d; ++k) {
      if (k == 0) size = d;
      else if (k > size) break; // colours: CGAL does not cast them
      if (!(d > -1 && d < beyond)) {
        std::ostringstream msg;
        msg.imbue(std::locale::classic());
        msg << "'" << name << "': face " << f << " of the OFF file gives " << (k == 0 ? "the vertex count " : "a vertex index ")
            << d << ", which is no count or index";
        throw invalid_input(msg.str());
      }
    }
  }
}

inline void check_off_counts(const std::string& text, const std::string& name)
{
  std::size_t counts_at = std::string::npos; // where CGAL reads the counts, after its keyword
  bool keyword_dimension = false;
  {
    // CGAL's OFF header: the keyword is a run of letters and digits, the character
    // that ends it is dropped, then (after blanks and comments) a digit starts the
    // counts, or another such run must be BINARY. Followed here so that every header
    // CGAL reads as binary is checked ("OFF\x8aBINARY" is one: fuzz_mesh).
    const auto alnum = [&](std::size_t i) { return std::isalnum(static_cast<unsigned char>(text[i])) != 0; };
    std::size_t p = 0;
    const auto skip_blank = [&] {
      for (;;) { // bounded: p only grows
        while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
        if (p >= text.size() || text[p] != '#') return;
        while (p < text.size() && text[p] != '\n') ++p;
      }
    };
    skip_blank();
    std::size_t k = p;
    while (k < text.size() && alnum(k)) ++k;
    if (k - p >= 3 && text.compare(k - 3, 3, "OFF") == 0) {
      const bool dimension = text.find('n', p) < k;
      p = (std::min)(k + 1, text.size());
      skip_blank();
      if (p < text.size() && !std::isdigit(static_cast<unsigned char>(text[p]))) {
        std::size_t e = p + 1;
        while (e < text.size() && alnum(e)) ++e;
        if (e - p == 6 && text.compare(p, 6, "BINARY") == 0) return check_binary_off_counts(text, e, dimension, name);
      }
      // "OFF\x82" "402 ...": the byte after the keyword is dropped, the counts follow
      if (p < text.size() && std::isdigit(static_cast<unsigned char>(text[p]))) {
        counts_at = p;
        keyword_dimension = dimension;
      }
    }
  }
  Header_scanner sc{text};
  std::string tok;
  bool dimension = keyword_dimension;
  if (counts_at != std::string::npos) {
    sc.pos = counts_at;
    if (!sc.next(tok)) return;
  } else if (!sc.next(tok)) return;
  else if (tok.size() >= 3 && tok.compare(tok.size() - 3, 3, "OFF") == 0) {
    dimension = tok.find('n') != std::string::npos;
    const std::size_t save = sc.pos;
    if (sc.next(tok) && tok.compare(0, 6, "BINARY") == 0) {
      // CGAL reads the keyword as a run of letters and digits ("BINARY?" is BINARY).
      const std::size_t start = sc.pos - tok.size();
      std::size_t end = start;
      while (end < text.size() && std::isalnum(static_cast<unsigned char>(text[end]))) ++end;
      if (end - start == 6) return check_binary_off_counts(text, end, dimension, name);
    }
    sc.pos = save;
    if (!sc.next(tok)) return;
  }
  if (dimension && !sc.next(tok)) return;
  unsigned long long nv = 0, nf = 0;
  bool over_v = false, over_f = false;
  if (!parse_count(tok, nv, over_v)) return;
  std::string tok_f;
  if (!sc.next(tok_f) || !parse_count(tok_f, nf, over_f)) return;
  const std::size_t body = text.size() - (std::min)(sc.pos, text.size());
  if (over_v || count_exceeds(nv, 4, body))
    throw invalid_input(absurd_count_message(name, "OFF", "vertices", tok, body));
  if (over_f || count_exceeds(nf, 2, body))
    throw invalid_input(absurd_count_message(name, "OFF", "faces", tok_f, body));
  if (count_exceeds(nv, 4, body - (std::min<std::size_t>)(body, 2 * nf)))
    throw invalid_input(absurd_count_message(name, "OFF", "vertices and " + tok_f + " faces", tok, body));
  // CGAL doubles the edge count in an int: refuse one that overflows it (fuzz_mesh).
  std::string tok_e;
  long long ne = 0;
  const std::size_t save = sc.pos;
  if (sc.next(tok_e)) {
    const auto r = std::from_chars(tok_e.data(), tok_e.data() + tok_e.size(), ne);
    // CGAL reads the leading integer of the token ("1111111111x" is 1111111111)
    if (r.ptr != tok_e.data() &&
        (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && (ne < -(1ll << 30) || ne >= (1ll << 30)))))
      throw invalid_input(absurd_count_message(name, "OFF", "edges", tok_e, body));
    // ... and reads the rest of that line as the first vertex or face ("0 1 1-03": a
    // face of -3 vertices, cast to size_t: UBSan, fuzz_mesh session 13)
    std::size_t rest = sc.pos - tok_e.size() + std::size_t(r.ptr - tok_e.data());
    while (rest < text.size() && text[rest] != '\n' && text[rest] != '#' &&
           std::isspace(static_cast<unsigned char>(text[rest])))
      ++rest;
    if (rest < text.size() && text[rest] != '\n' && text[rest] != '#')
      throw invalid_input("'" + name + "': the OFF counts line goes on after the edge count, with '" +
                          printable(text.substr(rest, text.find('\n', rest) - rest)) + "'");
  }
  sc.pos = save;
  check_off_face_entries(text, sc.pos, nv, nf, name);
}

/// A whole token that `stream >> t` reads as a number in full: an optionally
/// signed integer, or for a real type a decimal number with an optional exponent
/// ("nan", "inf" and hexadecimal floats are refused, as a stream may stop in them).
inline bool is_ascii_number(const std::string& tok, bool real)
{
  std::size_t i = 0;
  auto sign = [&] { if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) ++i; };
  auto digits = [&] {
    const std::size_t start = i;
    while (i < tok.size() && tok[i] >= '0' && tok[i] <= '9') ++i;
    return i - start;
  };
  sign();
  std::size_t mantissa = digits();
  if (real && i < tok.size() && tok[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (real && i < tok.size() && (tok[i] == 'e' || tok[i] == 'E')) {
    ++i;
    sign();
    if (digits() == 0) return false;
  }
  return i == tok.size();
}

/// PLY lists: CGAL sizes a list by the count it reads before reading the items,
/// so a count of 3e9 in a 1 kB file allocated gigabytes (found by fuzz_mesh). The
/// body is walked as the header lays it out, element by element, and a list that
/// claims more items than the rest of the body can hold (numbers in ASCII, bytes in
/// binary) is refused, and so is a binary body that ends early. In ASCII, CGAL reads
/// each number with `stream >> t` into an uninitialized `t` and, once one read has
/// failed (a token that is not a number, or the end of the body), every later read
/// leaves `t` as it was: a list count read then is garbage and sized gigabytes
/// (fuzz_mesh, session 12). So an ASCII body must hold, token by token, a number of
/// the property's kind for every property of every element.
template <class ElementList>
void check_ply_lists(const std::string& text, std::size_t body_start, const std::string& format,
                     const std::string& name, const ElementList& elements)
{
  const bool ascii = format == "ascii";
  const bool little = format == "binary_little_endian";
  if (!ascii && !little && format != "binary_big_endian") return;
  auto refuse = [&](const std::string& element, unsigned long long count, unsigned long long room) {
    throw invalid_input("'" + name + "': a list of element '" + printable(element) + "' claims " + std::to_string(count) +
                        " items where the rest of the file holds at most " + std::to_string(room));
  };
  std::size_t p = body_start;
  if (ascii) {
    auto not_a_number = [&](const std::string& element, unsigned long long k, const std::string& tok) {
      throw invalid_input("'" + name + "': the ASCII PLY body has '" + printable(tok) + "' where element '" +
                          printable(element) + "' " + std::to_string(k + 1) + " needs a number");
    };
    auto ends_early = [&](const std::string& element, unsigned long long k, unsigned long long n) {
      throw invalid_input("'" + name + "': the ASCII PLY body ends inside element '" + printable(element) + "' " +
                          std::to_string(k + 1) + " of " + std::to_string(n) + " (a truncated file?)");
    };
    std::size_t tokens = 0; // an upper bound on the items any list can still hold
    for (std::size_t i = p; i < text.size();) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size()) break;
      ++tokens;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    }
    auto next = [&](std::string& tok) {
      while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
      const std::size_t b = p;
      while (p < text.size() && !std::isspace(static_cast<unsigned char>(text[p]))) ++p;
      tok.assign(text, b, p - b);
      if (tokens > 0) --tokens;
      return !tok.empty();
    };
    std::string tok;
    for (const auto& e : elements)
      for (unsigned long long k = 0; k < e.n; ++k) // bounded: each step consumes a token
        for (const auto& prop : e.layout) {
          if (!next(tok)) ends_early(e.name, k, e.n);
          if (!prop.list) {
            if (!is_ascii_number(tok, prop.real)) not_a_number(e.name, k, tok);
            continue;
          }
          unsigned long long count = 0;
          bool over = false;
          if (!parse_count(tok, count, over)) not_a_number(e.name, k, tok);
          if (over || count > tokens) refuse(e.name, count, tokens);
          for (unsigned long long j = 0; j < count; ++j) {
            if (!next(tok)) ends_early(e.name, k, e.n);
            if (!is_ascii_number(tok, prop.item_real)) not_a_number(e.name, k, tok);
          }
        }
    return;
  }
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(text.data());
  // CGAL reads a binary number past the end into a variable it never set, and then
  // sizes a list by it (fuzz_mesh, session 9): a body that ends early is refused
  auto truncated = [&](const std::string& element, unsigned long long k, unsigned long long n) {
    throw invalid_input("'" + name + "': the binary PLY body ends after " + std::to_string(text.size() - body_start) +
                        " bytes, inside element '" + element + "' " + std::to_string(k + 1) + " of " +
                        std::to_string(n) + " (a truncated file?)");
  };
  for (const auto& e : elements)
    for (unsigned long long k = 0; k < e.n; ++k) // bounded: each step consumes a byte or more
      for (const auto& prop : e.layout) {
        const std::size_t room = text.size() - p;
        if (std::size_t(prop.count_bytes) > room) truncated(e.name, k, e.n);
        if (!prop.list) {
          p += std::size_t(prop.count_bytes);
          continue;
        }
        unsigned long long count = 0;
        for (int j = 0; j < prop.count_bytes; ++j) {
          const unsigned long long byte = bytes[p + std::size_t(little ? prop.count_bytes - 1 - j : j)];
          count = count << 8 | byte;
        }
        p += std::size_t(prop.count_bytes);
        // a signed count with its top bit set is negative: CGAL would read it as huge
        const unsigned long long rest = text.size() - p;
        if (count > rest / std::size_t(prop.item_bytes)) refuse(e.name, count, rest / std::size_t(prop.item_bytes));
        p += std::size_t(count) * std::size_t(prop.item_bytes);
      }
}

/// PLY: the header read line by line as CGAL reads it, up to the line that starts
/// with "end_header", checked, and written anew: the bytes handed to CGAL are this
/// canonical header (the signature, the format, each element and property on a line
/// of its own, nothing else) and the body as it was. So CGAL's reader sees exactly
/// the header checked here, whatever bytes the file had around the words: each
/// difference in reading junk between this scanner and CGAL's was a crash or a
/// gigabyte list (fuzz_mesh, sessions 8-13). Refused: a header line CGAL would
/// refuse, a property before any element (CGAL dereferences an empty list), an
/// element count that is not a non-negative integer ("-1" would wrap to 2^64 - 1),
/// a type that is not PLY's, counts the body cannot hold (every property of every
/// element takes at least one byte), and a body that does not hold what the header
/// lays out (check_ply_lists). A file whose first word is not "ply" is returned as
/// it is: CGAL refuses it.
inline std::string canonical_ply(const std::string& text, const std::string& name)
{
  {
    // CGAL reads the signature as the first word of the first line, after any
    // whitespace ("\v\vply" is a PLY file: fuzz_mesh, session 9)
    const std::string first = text.substr(0, text.find('\n'));
    Header_scanner sc{first};
    sc.comments = false;
    std::string signature;
    if (!sc.next(signature) || signature != "ply") return text;
  }
  // a property's bytes in a binary body: a scalar, or a list (count, then items)
  struct Property { bool list; int count_bytes; int item_bytes; bool real; bool item_real; };
  struct Element {
    std::string name, count;
    unsigned long long n;
    bool overflow;
    unsigned long long properties;
    std::vector<Property> layout;
    std::vector<std::string> property_lines; // "property TYPE NAME", canonical
  };
  auto type_bytes = [](const std::string& t) {
    if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
    if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
    if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
  };
  auto is_real = [](const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; };
  auto bad_line = [&](std::size_t line_number, const std::string& what) {
    throw invalid_input("'" + name + "': the PLY header's line " + std::to_string(line_number) + " " + what);
  };
  std::string format, version;
  std::vector<Element> elements;
  std::size_t pos = 0, line_number = 0, body_start = std::string::npos;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const std::string line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (line_number == 1) continue; // "ply"
    Header_scanner sc{line};
    sc.comments = false; // CGAL reads "fo#mat ascii" as the tag "fo#mat" (fuzz_mesh, session 13)
    if (line_number == 2) { // CGAL takes the second word, whatever the first is ("fo2mat")
      std::string tag;
      if (!sc.next(tag) || !sc.next(format) || !sc.next(version))
        bad_line(2, "is not 'format FORMAT VERSION'");
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        bad_line(2, "gives the format '" + printable(format) + "', which is not ascii, binary_little_endian or "
                    "binary_big_endian");
      continue;
    }
    std::string kw, a, b;
    // CGAL refuses a blank line in the header
    if (!sc.next(kw)) bad_line(line_number, "is blank");
    if (kw == "end_header") { body_start = (std::min)(pos, text.size()); break; }
    if (kw == "element") {
      if (!sc.next(a) || !sc.next(b)) bad_line(line_number, "is not 'element NAME COUNT'");
      Element e{a, b, 0, false, 0, {}, {}};
      if (!parse_count(b, e.n, e.overflow))
        throw invalid_input("'" + name + "': the PLY header gives element '" + printable(a) + "' the count '" +
                            printable(b) + "', which is not a non-negative integer");
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty())
        throw invalid_input("'" + name + "': the PLY header has a property (line " + std::to_string(line_number) +
                            ") before any element");
      Element& e = elements.back();
      ++e.properties;
      // CGAL reads these properties through a cast to the type it expects and
      // dereferences the null result of a wrong type (found by fuzz_mesh).
      // CGAL reads on past a type it does not know, and then a list count in the
      // data as its size (fuzz_mesh): only PLY's types are accepted
      auto not_a_type = [&](const std::string& t) {
        bad_line(line_number, "gives the type '" + printable(t) + "', which is not a PLY type");
      };
      std::string type, prop;
      if (!sc.next(type) || !sc.next(prop)) not_a_type(type);
      if (type == "list") { // "list COUNT_TYPE ITEM_TYPE NAME": a list where a number is read crashes too
        std::string item;
        if (!sc.next(item)) not_a_type("list " + prop);
        if (type_bytes(prop) == 0) not_a_type(prop);
        if (type_bytes(item) == 0) not_a_type(item);
        // CGAL makes no property of a list counted by a real: the rest of the line
        // would then be read out of step with the header
        if (is_real(prop)) bad_line(line_number, "counts a list by the real type '" + prop + "'; a list count is an integer type");
        e.layout.push_back({true, type_bytes(prop), type_bytes(item), false, is_real(item)});
        type += " " + prop + " " + item;
        if (!sc.next(prop)) bad_line(line_number, "gives a list no name");
      } else {
        if (type_bytes(type) == 0) not_a_type(type);
        e.layout.push_back({false, type_bytes(type), 0, is_real(type), false});
      }
      e.property_lines.push_back("property " + type + " " + prop);
      auto refuse = [&](const char* wanted) {
        throw invalid_input("'" + name + "': the PLY property '" + printable(prop) + "' of element '" + printable(e.name) +
                            "' has type '" + type + "'; CGAL reads it only as " + wanted);
      };
      const bool real = is_real(type);
      const bool uint = type == "uint" || type == "uint32";
      if ((e.name == "vertex" || e.name == "vertices") && (prop == "x" || prop == "y" || prop == "z") && !real)
        refuse("float or double");
      if (e.name == "halfedge" && (prop == "source" || prop == "target") && !uint) refuse("uint");
    }
    // other lines (comment, obj_info, anything else) CGAL skips, and so does the
    // canonical header
  }
  // CGAL reads on without one, and then a list count in the data as its size
  if (body_start == std::string::npos)
    throw invalid_input("'" + name + "': the PLY header has no end_header line");
  const std::size_t body = text.size() - body_start;
  unsigned long long needed = 0;
  for (const Element& e : elements) {
    const unsigned long long per = (std::max<unsigned long long>)(1, e.properties);
    if (e.overflow || count_exceeds(e.n, per, body) || count_exceeds(e.n * per + needed, 1, body))
      throw invalid_input(absurd_count_message(name, "PLY", printable(e.name) + " elements", e.count, body));
    needed += e.n * per;
  }
  check_ply_lists(text, body_start, format, name, elements);
  std::string out = "ply\nformat " + format + " " + version + "\n";
  for (const Element& e : elements) {
    out += "element " + e.name + " " + e.count + "\n";
    for (const std::string& l : e.property_lines) out += l + "\n";
  }
  out += "end_header\n";
  out.append(text, body_start, std::string::npos);
  return out;
}

/// Binary STL: an 80-byte header, a 32-bit triangle count, 50 bytes per
/// triangle. Files starting with "solid" are (taken as) ASCII by CGAL.
inline void check_stl_counts(const std::string& text, const std::string& name)
{
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (text.compare(i, 5, "solid") == 0 || text.size() < 84) return;
  const unsigned char* c = reinterpret_cast<const unsigned char*>(text.data()) + 80;
  const std::uint32_t n = std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16 |
                          std::uint32_t(c[3]) << 24;
  if (count_exceeds(n, 50, text.size() - 84))
    throw invalid_input(absurd_count_message(name, "binary STL", "triangles", std::to_string(n), text.size() - 84));
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_INPUT_TEXT_H
