// A pull reader of the plain XML that SVG drawings are written in, read once from the text with no
// tree: start tags (name, attributes as views into the text), end tags and the end of the document.
// It reads a strict subset of what pugixml's parse (the reference reader of svg_parse.cpp) accepts
// and reads it the same way; anything outside the subset is "unsupported", never an error, so that
// the caller can hand the text to the reference reader, which words every error.
//   The subset: ASCII names ([A-Za-z_:][A-Za-z0-9_:.-]*), attributes name="value" or 'value'
//   separated by whitespace, values without '&', '<' or '\r' (tabs and newlines in them read as
//   spaces, as pugixml's parse_wconv_attribute reads them), one root element with matching end
//   tags, comments and processing instructions anywhere, a DOCTYPE without an internal subset
//   before the root, text inside elements (not read), only whitespace and comments around the
//   root, and no NUL byte anywhere.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace softgfx {

struct SvgXmlAttribute {
  std::string_view name, value;
};

class SvgXmlReader {
 public:
  enum class Event {
    Start,        // a start tag (or an empty-element tag: self_closing())
    End,          // the end tag of the innermost open element
    Done,         // the end of a document within the subset
    Unsupported,  // the text is outside the subset (or not XML): read it with the reference reader
  };

  explicit SvgXmlReader(std::string_view text);

  Event next();

  // The last start tag's name, the offset of its name in the text, whether it was <name .../>, and
  // its attributes in document order (valid until the next call of next()).
  std::string_view name() const { return name_; }
  std::size_t offset() const { return offset_; }
  bool self_closing() const { return self_closing_; }
  const std::vector<SvgXmlAttribute>& attributes() const { return attrs_; }

 private:
  bool skip_markup();      // a comment, processing instruction or DOCTYPE at pos_ ('<!' or '<?')
  Event start_tag();       // at '<' + a name start
  Event end_tag();         // at '</'
  bool attribute_value(std::size_t begin, std::size_t end);  // checks and converts one value

  std::string_view t_;
  std::size_t pos_ = 0;
  std::vector<std::string_view> open_;  // names of the open elements
  bool root_seen_ = false, root_closed_ = false;
  std::string_view name_;
  std::size_t offset_ = 0;
  bool self_closing_ = false;
  std::vector<SvgXmlAttribute> attrs_;
  // Values with tabs or newlines, converted into scratch_; their views are set once the tag is
  // complete (scratch_ may grow while it is read).
  struct Converted {
    std::size_t attribute, offset, size;
  };
  std::string scratch_;
  std::vector<Converted> converted_;
};

}  // namespace softgfx
