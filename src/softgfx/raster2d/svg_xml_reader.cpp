// The pull reader of SVG's XML subset (svg_xml_reader.h): one forward pass over the text with a
// stack of the open element names.  Invariant: whatever it returns as Start/End/Done, pugixml's
// parse (parse_escapes | parse_wconv_attribute | parse_eol) accepts and reads into the same
// elements and attribute values; everything else is Unsupported (checked by svg_stream_test.cpp
// and the svg fuzz target, which compare the two readers' documents).
#include <softgfx/raster2d/svg_xml_reader.h>

#include <array>
#include <cstring>

namespace softgfx {
namespace {

enum : unsigned char { kNameStart = 1, kNameChar = 2, kSpace = 4, kValueSpecial = 8, kDoubleQuote = 16, kSingleQuote = 32 };

// Character classes: names are ASCII letters, '_' and ':' then also digits, '-' and '.' (a subset
// of pugixml's ct_start_symbol / ct_symbol); whitespace is XML's four (pugixml's ct_space); in a
// value, '&' (an entity), '<' and '\r' are outside the subset and '\t', '\n' are converted.
constexpr std::array<unsigned char, 256> kXmlClass = [] {
  std::array<unsigned char, 256> c{};
  for (int i = 'a'; i <= 'z'; ++i) c[static_cast<std::size_t>(i)] = kNameStart | kNameChar;
  for (int i = 'A'; i <= 'Z'; ++i) c[static_cast<std::size_t>(i)] = kNameStart | kNameChar;
  for (int i = '0'; i <= '9'; ++i) c[static_cast<std::size_t>(i)] = kNameChar;
  c['_'] = c[':'] = kNameStart | kNameChar;
  c['-'] = c['.'] = kNameChar;
  c[' '] = kSpace;
  c['\t'] = c['\n'] = kSpace | kValueSpecial;
  c['\r'] = kSpace | kValueSpecial;
  c['&'] = c['<'] = kValueSpecial;
  c['"'] = kDoubleQuote;
  c['\''] = kSingleQuote;
  return c;
}();

bool has_class(char ch, unsigned char k) { return (kXmlClass[static_cast<unsigned char>(ch)] & k) != 0; }

}  // namespace

SvgXmlReader::SvgXmlReader(std::string_view text) : t_(text) {
  // pugixml reads a NUL byte as the end of the text: such text is for it alone.
  if (std::memchr(t_.data(), '\0', t_.size())) pos_ = std::string_view::npos;
}

SvgXmlReader::Event SvgXmlReader::next() {
  if (pos_ == std::string_view::npos) return Event::Unsupported;
  const std::size_t n = t_.size();
  while (pos_ < n) {
    if (t_[pos_] != '<') {
      const std::size_t lt = t_.find('<', pos_);
      const std::size_t end = lt == std::string_view::npos ? n : lt;
      if (open_.empty()) {  // around the root: whitespace only
        for (std::size_t i = pos_; i < end; ++i)
          if (!has_class(t_[i], kSpace)) return Event::Unsupported;
      }
      pos_ = end;
      continue;
    }
    if (pos_ + 1 >= n) return Event::Unsupported;
    const char c = t_[pos_ + 1];
    if (c == '!' || c == '?') {
      if (!skip_markup()) return Event::Unsupported;
      continue;
    }
    if (c == '/') return end_tag();
    if (has_class(c, kNameStart)) return start_tag();
    return Event::Unsupported;
  }
  return root_closed_ && open_.empty() ? Event::Done : Event::Unsupported;
}

bool SvgXmlReader::skip_markup() {
  const std::string_view rest = t_.substr(pos_);
  if (rest.starts_with("<!--")) {
    // pugixml scans for the first "-->" after "<!--".
    const std::size_t e = t_.find("-->", pos_ + 4);
    if (e == std::string_view::npos) return false;
    pos_ = e + 3;
    return true;
  }
  if (rest.starts_with("<?")) {
    // A processing instruction (the XML declaration too): a target name, then up to "?>".
    std::size_t i = pos_ + 2;
    if (i >= t_.size() || !has_class(t_[i], kNameStart)) return false;
    while (i < t_.size() && has_class(t_[i], kNameChar)) ++i;
    const std::size_t e = t_.find("?>", i);
    if (e == std::string_view::npos) return false;
    pos_ = e + 2;
    return true;
  }
  if (rest.starts_with("<!DOCTYPE") && open_.empty() && !root_seen_) {
    // Quoted identifiers may hold anything but their quote; an internal subset ('[') or markup
    // inside is for the reference reader.
    for (std::size_t i = pos_ + 9; i < t_.size(); ++i) {
      const char ch = t_[i];
      if (ch == '"' || ch == '\'') {
        const std::size_t q = t_.find(ch, i + 1);
        if (q == std::string_view::npos) return false;
        i = q;
      } else if (ch == '[' || ch == '<') {
        return false;
      } else if (ch == '>') {
        pos_ = i + 1;
        return true;
      }
    }
    return false;
  }
  return false;  // CDATA sections and the rest
}

SvgXmlReader::Event SvgXmlReader::end_tag() {
  if (open_.empty()) return Event::Unsupported;
  const std::string_view name = open_.back();
  std::size_t i = pos_ + 2;
  if (t_.substr(i, name.size()) != name) return Event::Unsupported;
  i += name.size();
  while (i < t_.size() && has_class(t_[i], kSpace)) ++i;
  if (i >= t_.size() || t_[i] != '>') return Event::Unsupported;  // also a longer name
  pos_ = i + 1;
  open_.pop_back();
  if (open_.empty()) root_closed_ = true;
  return Event::End;
}

bool SvgXmlReader::attribute_value(std::size_t begin, std::size_t end) {
  bool convert = false;
  for (std::size_t i = begin; i < end; ++i) {
    const char ch = t_[i];
    if (!has_class(ch, kValueSpecial)) continue;
    if (ch == '&' || ch == '<' || ch == '\r') return false;
    convert = true;  // '\t' or '\n'
  }
  if (!convert) {
    attrs_.back().value = t_.substr(begin, end - begin);
    return true;
  }
  // parse_wconv_attribute: each tab and newline is a space.
  converted_.push_back({attrs_.size() - 1, scratch_.size(), end - begin});
  for (std::size_t i = begin; i < end; ++i) scratch_ += has_class(t_[i], kSpace) ? ' ' : t_[i];
  return true;
}

SvgXmlReader::Event SvgXmlReader::start_tag() {
  if (root_closed_) return Event::Unsupported;  // a second top-level element
  const std::size_t n = t_.size();
  std::size_t i = pos_ + 1;
  offset_ = i;
  while (i < n && has_class(t_[i], kNameChar)) ++i;
  name_ = std::string_view(t_.data() + offset_, i - offset_);
  attrs_.clear();
  converted_.clear();
  scratch_.clear();
  for (;;) {
    if (i >= n) return Event::Unsupported;
    if (t_[i] == '>') {
      self_closing_ = false;
      ++i;
      break;
    }
    if (t_[i] == '/') {
      if (i + 1 >= n || t_[i + 1] != '>') return Event::Unsupported;
      self_closing_ = true;
      i += 2;
      break;
    }
    // Whitespace, then an attribute, '>' or '/>'.
    if (!has_class(t_[i], kSpace)) return Event::Unsupported;
    while (i < n && has_class(t_[i], kSpace)) ++i;
    if (i >= n) return Event::Unsupported;
    if (!has_class(t_[i], kNameStart)) continue;  // '>', '/>' or unsupported, decided above
    const std::size_t a0 = i;
    while (i < n && has_class(t_[i], kNameChar)) ++i;
    attrs_.push_back({std::string_view(t_.data() + a0, i - a0), {}});
    while (i < n && has_class(t_[i], kSpace)) ++i;
    if (i >= n || t_[i] != '=') return Event::Unsupported;
    ++i;
    while (i < n && has_class(t_[i], kSpace)) ++i;
    if (i >= n || (t_[i] != '"' && t_[i] != '\'')) return Event::Unsupported;
    // One pass to the closing quote, stopping also at the characters that need a look
    // (attribute_value): one class test per character.
    const unsigned char quote = t_[i] == '"' ? kDoubleQuote : kSingleQuote;
    const std::size_t v0 = ++i;
    bool special = false;
    for (;;) {
      while (i < n && !has_class(t_[i], quote | kValueSpecial)) ++i;
      if (i >= n || has_class(t_[i], quote)) break;
      special = true;
      ++i;
    }
    if (i >= n) return Event::Unsupported;
    if (!special) attrs_.back().value = std::string_view(t_.data() + v0, i - v0);
    else if (!attribute_value(v0, i)) return Event::Unsupported;
    ++i;
  }
  // The converted values' views, now that scratch_ no longer grows.
  for (const Converted& c : converted_) attrs_[c.attribute].value = std::string_view(scratch_).substr(c.offset, c.size);
  pos_ = i;
  if (!root_seen_) root_seen_ = true;
  if (self_closing_) {
    if (open_.empty()) root_closed_ = true;
  } else {
    open_.push_back(name_);
  }
  return Event::Start;
}

}  // namespace softgfx
