#pragma once

#include <string>
#include <vector>

namespace ob::report {

//! A table: a header row and rows of cells. Cells are plain text with two inline marks that both
//! renderers understand: `code` and **bold**.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  //! Per column: true for right alignment (numbers); missing entries mean left.
  std::vector<bool> right;
};

//! A figure: a PNG written to `file` (relative to the report) and embedded in the HTML.
struct Figure {
  std::string file;     //!< e.g. "report_figures/abort_rate.png"
  std::string alt;      //!< short description (img alt text)
  std::string caption;  //!< shown under the figure
  std::vector<unsigned char> png;
  std::string svg;  //!< the same figure as an SVG document; "" when there is none
};

//! A report as a sequence of blocks, rendered to Markdown (figures referenced by file) and to a
//! self-contained HTML page (figures embedded as base64 data URIs, inline CSS, no scripts, no
//! external resource). Both renderings come from the same blocks, so they say the same.
class Document {
 public:
  void heading(int level, const std::string& text);
  void paragraph(const std::string& text);
  //! A small-print paragraph (notes on method under a table).
  void note(const std::string& text);
  void bullets(const std::vector<std::string>& items);
  void table(const Table& table);
  void figure(const Figure& figure);
  //! key: value lines shown as a two-column table without a header (the report header).
  void keyValues(const std::vector<std::pair<std::string, std::string>>& items);
  //! A table of contents here: a nested list of links to every heading of levels 2 ..
  //! `max_level` of the whole document (those before it too). Every heading has an anchor: its
  //! anchor() id, made unique with -1, -2, ... as GitHub does.
  void contents(int max_level = 3);

  std::string markdown() const;
  std::string html(const std::string& title) const;
  const std::vector<Figure>& figures() const { return figures_; }

 private:
  enum class Kind { kHeading, kParagraph, kNote, kBullets, kTable, kFigure, kKeyValues, kContents };
  struct Block {
    Kind kind;
    int level = 0;
    std::string text;
    std::vector<std::string> items;
    Table table;
    std::size_t figure = 0;  //!< index into figures_
  };
  //! Anchor ids of the blocks (empty for blocks that are not headings), unique in the document.
  std::vector<std::string> anchors() const;
  std::vector<Block> blocks_;
  std::vector<Figure> figures_;
};

//! GitHub's anchor of a heading: lower case, inline marks and punctuation dropped (ASCII letters,
//! digits, '-' and '_' kept), spaces as '-'. "Scenario `rock_in_grass`" -> "scenario-rock_in_grass".
std::string anchor(const std::string& heading);

//! RFC 4648 base64 (with padding).
std::string base64Encode(const std::vector<unsigned char>& data);
//! Inverse of base64Encode; throws std::invalid_argument on a character outside the alphabet or
//! a bad length.
std::vector<unsigned char> base64Decode(const std::string& text);
//! Escapes &, <, >, " for HTML text and attributes.
std::string htmlEscape(const std::string& text);

}  // namespace ob::report
