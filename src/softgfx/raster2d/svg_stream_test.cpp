// The pull reader of SVG's XML subset against its reference, pugixml's tree: the events it gives
// for hand-written tags, what it leaves to the tree, and the documents of both readers on the
// project's drawings, on edge cases and on seeded random mutations of a drawing.
#include <softgfx/raster2d/svg_parse_paths.h>
#include <softgfx/raster2d/svg_xml_reader.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include <softgfx/util/error.h>
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR

namespace softgfx {
namespace {

using XmlEvent = SvgXmlReader::Event;

// What the reader gives, written out: "<name a=v ...>" ("/>" when self-closing), "</>" for an
// end tag, then "done" or "unsupported".
std::string xml_events_of(std::string_view text) {
  SvgXmlReader r(text);
  std::string out;
  for (;;) {
    const XmlEvent e = r.next();
    if (e == XmlEvent::Done) return out + "done";
    if (e == XmlEvent::Unsupported) return out + "unsupported";
    if (e == XmlEvent::End) {
      out += "</>";
      continue;
    }
    out += '<';
    out += r.name();
    for (const SvgXmlAttribute& a : r.attributes()) {
      out += ' ';
      out += a.name;
      out += '=';
      out += a.value;
    }
    out += r.self_closing() ? "/>" : ">";
  }
}

TEST(SvgXmlReader, ReadsTagsAttributesAndEndTags) {
  EXPECT_EQ(xml_events_of("<svg a=\"1\" b='x y'><g><line x1=\"2\"/></g></svg>"),
            "<svg a=1 b=x y><g><line x1=2/></></>done");
  // Whitespace around '=' and before '>' or '/>', in end tags, and around the root.
  EXPECT_EQ(xml_events_of("\n <svg  a = \"1\"\n><g\t/></svg >\n"), "<svg a=1><g/></>done");
  // A double quote inside single quotes and the reverse are plain characters.
  EXPECT_EQ(xml_events_of("<svg a='say \"hi\"' b=\"it's\"/>"), "<svg a=say \"hi\" b=it's/>done");
}

TEST(SvgXmlReader, ReadsTabsAndNewlinesInValuesAsSpaces) {
  SvgXmlReader r("<svg points=\"1\t2\n3 4\" d=\"M0\n0\" id=\"plain\"/>");
  ASSERT_EQ(r.next(), XmlEvent::Start);
  ASSERT_EQ(r.attributes().size(), 3u);
  EXPECT_EQ(r.attributes()[0].value, "1 2 3 4");
  EXPECT_EQ(r.attributes()[1].value, "M0 0");
  EXPECT_EQ(r.attributes()[2].value, "plain");
  EXPECT_EQ(r.offset(), 1u);  // the name's offset, after '<'
  EXPECT_EQ(r.next(), XmlEvent::Done);
}

TEST(SvgXmlReader, SkipsCommentsProcessingInstructionsDoctypeAndText) {
  EXPECT_EQ(xml_events_of("<?xml version=\"1.0\"?>\n<!-- a <b> -- c -->\n"
                          "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" \"http://x/y>z.dtd\">\n"
                          "<svg><title>a & b > c</title><?pi x?><!----></svg><!-- end -->\n"),
            "<svg><title></></>done");
}

TEST(SvgXmlReader, LeavesEverythingElseToTheTree) {
  EXPECT_EQ(xml_events_of(""), "unsupported");
  EXPECT_EQ(xml_events_of("<svg>"), "<svg>unsupported");
  EXPECT_EQ(xml_events_of("<svg></g>"), "<svg>unsupported");
  EXPECT_EQ(xml_events_of("<svg></svgx>"), "<svg>unsupported");
  EXPECT_EQ(xml_events_of("<svg/><svg/>"), "<svg/>unsupported");
  EXPECT_EQ(xml_events_of("x<svg/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg/>x"), "<svg/>unsupported");
  EXPECT_EQ(xml_events_of("<svg a=\"&amp;\"/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg a=\"x\ry\"/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg a=\"<\"/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg a=1/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg a/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg a=\"1\"b=\"2\"/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg><![CDATA[x]]></svg>"), "<svg>unsupported");
  EXPECT_EQ(xml_events_of("<!DOCTYPE svg [<!ENTITY e \"x\">]><svg/>"), "unsupported");
  EXPECT_EQ(xml_events_of("<svg><!DOCTYPE svg></svg>"), "<svg>unsupported");
  EXPECT_EQ(xml_events_of("<svg><!-- unterminated </svg>"), "<svg>unsupported");
  EXPECT_EQ(xml_events_of("<\xc3\xa9/>"), "unsupported");
  EXPECT_EQ(xml_events_of("\xef\xbb\xbf<svg/>"), "unsupported");
  EXPECT_EQ(xml_events_of("< svg/>"), "unsupported");
  EXPECT_EQ(xml_events_of(std::string_view("<svg/>\0", 7)), "unsupported");  // NUL: for pugixml alone
}

// Both readers on one text: where the pull reader gives a document, the tree gives the same one;
// where it rejects the text, so does the tree; parse_svg gives the tree's result.  Returns whether
// the pull reader read the text.
bool expect_same_documents(const std::string& text, const SvgLimits& limits = {}) {
  std::optional<SvgDocument> streamed;
  bool stream_error = false;
  try {
    streamed = parse_svg_streaming(text, "t.svg", limits);
  } catch (const Error&) {
    stream_error = true;
  }
  std::optional<SvgDocument> tree;
  std::string tree_error;
  try {
    tree = parse_svg_tree(text, "t.svg", limits);
  } catch (const Error& e) {
    tree_error = e.what();
  }
  if (streamed) {
    EXPECT_TRUE(tree.has_value()) << text << "\ntree: " << tree_error;
    if (tree) {
      EXPECT_TRUE(svg_documents_equal(*streamed, *tree)) << text;
    }
  }
  if (stream_error) {
    EXPECT_FALSE(tree.has_value()) << text;
  }
  // parse_svg: the tree's document or error.
  try {
    const SvgDocument d = parse_svg(text, "t.svg", limits);
    EXPECT_TRUE(tree.has_value()) << text;
    if (tree) {
      EXPECT_TRUE(svg_documents_equal(d, *tree)) << text;
    }
  } catch (const Error& e) {
    EXPECT_EQ(e.what(), tree_error) << text;
  }
  return streamed.has_value();
}

TEST(SvgStream, ProjectDrawingsReadAlikeByBothReaders) {
  for (const char* file : {"examples/svg/house.svg", "examples/svg/paths.svg", "fuzz/corpus/svg/shapes.svg",
                           "fuzz/corpus/svg/paths.svg", "fuzz/corpus/svg/strokes.svg", "fuzz/corpus/svg/markup.svg"}) {
    std::ifstream in(std::string(SOFTGFX_SOURCE_DIR) + "/" + file, std::ios::binary);
    ASSERT_TRUE(in) << file;
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_TRUE(expect_same_documents(ss.str())) << file << " is outside the pull reader's subset";
  }
}

TEST(SvgStream, EdgeCasesReadAlikeByBothReaders) {
  const char* head = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"40\" height=\"30\">";
  const std::string cases[] = {
      // Skipped subtrees (silent, unsupported, foreign namespace, display none) with children.
      std::string(head) + "<defs><g><rect width=\"5\" height=\"5\"/></g></defs><circle r=\"3\"/></svg>",
      std::string(head) + "<text x=\"1\"><tspan>a</tspan></text><rect width=\"5\" height=\"5\"/></svg>",
      std::string(head) + "<ink:x><g/></ink:x><svg:rect width=\"2\" height=\"2\"/></svg>",
      std::string(head) + "<g display=\"none\"><rect width=\"5\" height=\"5\"/></g><line x2=\"9\" stroke=\"red\"/></svg>",
      // Shapes with children (not read), self-closing and empty groups, nested viewports.
      std::string(head) + "<rect width=\"5\" height=\"5\"><title>r</title><rect width=\"9\"/></rect><g/><g></g></svg>",
      std::string(head) + "<svg x=\"2\" viewBox=\"0 0 10 10\" width=\"20\" height=\"20\"><circle cx=\"5\" cy=\"5\" r=\"4\"/></svg></svg>",
      // Inherited style and transforms; multi-line values; duplicate attributes (first wins for
      // lookups, the last for presentation attributes, as in pugixml's tree).
      std::string(head) + "<g fill=\"red\" transform=\"translate(2,3)\n scale(2)\"><polygon points=\"0,0\n5,0\t5,5\"/></g></svg>",
      std::string(head) + "<rect width=\"5\" width=\"7\" height=\"5\" fill=\"red\" fill=\"blue\" style=\"stroke:red\" style=\"x\"/></svg>",
      std::string(head) + "<path d=\"M1 1 L 5 5 Q 9 1 3 3 A 2 2 0 0 1 8 8 Z\"/><!-- c --><?pi?></svg>\n<!-- after -->\n",
      // Errors, in both readers alike.
      std::string(head) + "<rect width=\"x\"/></svg>",
      std::string(head) + "<rect width=\"x\"/></svg><svg/>",  // an XML error after a value error
      std::string(head) + "<path d=\"L 1 1\"/><g></svg>",
      std::string(head) + "<blink/><marquee/></svg>",  // warnings
      "<html/>",
      "<svg viewBox=\"0 0 0 1\"/>",
  };
  for (const std::string& c : cases) expect_same_documents(c);
  // The element and depth limits.
  SvgLimits small;
  small.max_elements = 3;
  small.max_depth = 2;
  expect_same_documents(std::string(head) + "<g><g><g><rect/></g></g></g></svg>", small);
  expect_same_documents(std::string(head) + "<rect/><rect/><rect/></svg>", small);
  expect_same_documents(std::string(head) + "<defs><g><g><g/></g></g></defs><rect/></svg>", small);
}

// Seeded random edits of a drawing (characters that matter to XML inserted, deleted or replaced):
// wherever the pull reader reads the result, the tree reads the same document.
TEST(SvgStream, RandomMutationsReadAlikeByBothReaders) {
  const std::string base =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"40\" height=\"30\" "
      "viewBox=\"0 0 40 30\">\n  <!-- c -->\n  <g fill=\"red\" style=\"stroke: blue; stroke-width: 2\">\n"
      "    <rect x=\"1\" y=\"2\" width=\"10\" height=\"8\" rx=\"2\"/>\n    <circle cx='20' cy='15' r='6'/>\n"
      "    <line x1=\"0\" y1=\"0\" x2=\"39\" y2=\"29\"/>\n  </g>\n  <defs><rect width=\"5\"/></defs>\n"
      "  <polyline points=\"1,1 5,9\n 9,1\" fill=\"none\" stroke=\"#0a0\"/>\n  <path d=\"M2 2h5v5z\"/>\n</svg>\n";
  const std::string alphabet = "<>/=\"' \t\n\r!?-&:abgx1";
  std::mt19937 rng(7);
  int read = 0;
  for (int k = 0; k < 3000; ++k) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % (t.size() + 1);
      const char ch = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0: t.insert(at, 1, ch); break;
        case 1: if (at < t.size()) t.erase(at, 1); break;
        default: if (at < t.size()) t[at] = ch; break;
      }
    }
    if (expect_same_documents(t)) ++read;
  }
  // Not a vacuous comparison: many of the edited drawings are read by the pull reader (the rest
  // are errors or outside its subset).
  EXPECT_GT(read, 500);
}

// Coordinates are read by a fast path for short decimals (Clinger's: m / 10^k, both exact) and by
// from_chars otherwise: every value must be from_chars' double, bit for bit.
TEST(SvgStream, CoordinatesAreTheDoublesOfFromChars) {
  std::mt19937 rng(11);
  for (int k = 0; k < 4000; ++k) {
    // Up to 17 digits with the point anywhere, a sign, now and then an exponent or leading zeros.
    std::string num = (rng() % 4 == 0) ? "-" : "";
    const int digits = 1 + static_cast<int>(rng() % 17), point = static_cast<int>(rng() % (digits + 2)) - 1;
    if (rng() % 8 == 0) num += "00";
    for (int d = 0; d < digits; ++d) {
      if (d == point) num += '.';
      num += static_cast<char>('0' + rng() % 10);
    }
    if (point == digits) num += '.';
    if (rng() % 10 == 0) num += "e-" + std::to_string(rng() % 5);
    double expect = 0;
    std::from_chars(num.data(), num.data() + num.size(), expect);
    if (!(std::fabs(expect) <= 1e15)) continue;
    const SvgDocument d = parse_svg("<svg><line x1=\"" + num + "\" x2=\"1\" stroke=\"red\"/></svg>");
    ASSERT_EQ(d.items.size(), 1u) << num;
    const double got = d.items[0].path.commands()[0].p[0].x;
    EXPECT_EQ(std::memcmp(&got, &expect, sizeof got), 0) << num << ": " << got << " vs " << expect;
  }
}

}  // namespace
}  // namespace softgfx
