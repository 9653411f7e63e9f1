#include "report/document.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ob::report {
namespace {

const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

//! Inline marks to HTML: `code` and **bold**; everything else escaped.
std::string inlineHtml(const std::string& text) {
  std::string out;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && c == '*' && i + 1 < text.size() && text[i + 1] == '*') {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else {
      out += htmlEscape(std::string(1, c));
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  return out;
}

//! A cell for a Markdown table: '|' escaped, no line breaks.
std::string mdCell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

void mdTable(std::ostringstream& md, const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, const std::vector<bool>& right) {
  md << "|";
  for (const auto& h : header) md << " " << mdCell(h) << " |";
  md << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i)
    md << ((i < right.size() && right[i]) ? " ---: |" : " --- |");
  md << "\n";
  for (const auto& row : rows) {
    md << "|";
    for (std::size_t i = 0; i < header.size(); ++i)
      md << " " << (i < row.size() ? mdCell(row[i]) : "") << " |";
    md << "\n";
  }
  md << "\n";
}

// Compact, print-friendly; no web fonts, no external resources.
const char kCss[] = R"(body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;font-size:14px;
line-height:1.45;color:#1a1a1a;max-width:1180px;margin:24px auto;padding:0 16px;background:#fff}
h1{font-size:24px;margin:0 0 12px}h2{font-size:19px;margin:28px 0 8px;border-bottom:1px solid #ccc;
padding-bottom:3px}h3{font-size:16px;margin:20px 0 6px}p{margin:6px 0}
table{border-collapse:collapse;margin:8px 0 10px;font-size:13px;max-width:100%}
th,td{border:1px solid #d0d0d0;padding:3px 6px;vertical-align:top;overflow-wrap:anywhere}
th{background:#f0f0f0;text-align:left;font-weight:600;overflow-wrap:normal}td.r,th.r{text-align:right}td.r{white-space:nowrap}
td.r code,td code{word-break:break-all}nav.toc{font-size:13px}nav.toc ul{margin:2px 0 2px 18px}
tr:nth-child(even) td{background:#fafafa}table.kv td:first-child{font-weight:600;background:#f5f5f5}
code{font-family:"DejaVu Sans Mono",monospace;font-size:12px;background:#f3f3f3;padding:0 3px}
p.note{font-size:12px;color:#555}figure{margin:12px 0 18px}
figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:12px;color:#444;margin-top:4px}ul{margin:4px 0 8px 18px;padding:0})";

}  // namespace

void Document::heading(int level, const std::string& text) {
  blocks_.push_back({Kind::kHeading, level, text, {}, {}, 0});
}
void Document::paragraph(const std::string& text) {
  blocks_.push_back({Kind::kParagraph, 0, text, {}, {}, 0});
}
void Document::note(const std::string& text) { blocks_.push_back({Kind::kNote, 0, text, {}, {}, 0}); }
void Document::bullets(const std::vector<std::string>& items) {
  blocks_.push_back({Kind::kBullets, 0, "", items, {}, 0});
}
void Document::table(const Table& table) { blocks_.push_back({Kind::kTable, 0, "", {}, table, 0}); }
void Document::figure(const Figure& figure) {
  figures_.push_back(figure);
  blocks_.push_back({Kind::kFigure, 0, "", {}, {}, figures_.size() - 1});
}
void Document::contents(int max_level) { blocks_.push_back({Kind::kContents, max_level, "", {}, {}, 0}); }

std::vector<std::string> Document::anchors() const {
  std::vector<std::string> out(blocks_.size());
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    if (blocks_[i].kind != Kind::kHeading) continue;
    const std::string base = anchor(blocks_[i].text);
    const int n = seen[base]++;
    out[i] = n == 0 ? base : base + "-" + std::to_string(n);
  }
  return out;
}

std::string anchor(const std::string& heading) {
  std::string out;
  for (const char ch : heading) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) && c < 128) {
      out += static_cast<char>(std::tolower(c));
    } else if (c == '-' || c == '_') {
      out += ch;
    } else if (c == ' ') {
      out += '-';
    }
  }
  return out;
}

void Document::keyValues(const std::vector<std::pair<std::string, std::string>>& items) {
  Block b{Kind::kKeyValues, 0, "", {}, {}, 0};
  for (const auto& [k, v] : items) b.table.rows.push_back({k, v});
  blocks_.push_back(std::move(b));
}

std::string Document::markdown() const {
  std::ostringstream md;
  const std::vector<std::string> ids = anchors();
  const bool contents =
      std::any_of(blocks_.begin(), blocks_.end(), [](const Block& b) { return b.kind == Kind::kContents; });
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const Block& b = blocks_[bi];
    switch (b.kind) {
      case Kind::kHeading:
        // Where a table of contents links to it, an explicit anchor as well: renderers that make
        // their own ids may differ from GitHub's.
        if (contents && b.level >= 2) md << "<a id=\"" << ids[bi] << "\"></a>\n\n";
        md << std::string(static_cast<std::size_t>(b.level), '#') << " " << b.text << "\n\n";
        break;
      case Kind::kContents:
        for (std::size_t i = 0; i < blocks_.size(); ++i) {
          const Block& h = blocks_[i];
          if (h.kind != Kind::kHeading || h.level < 2 || h.level > b.level) continue;
          md << std::string(static_cast<std::size_t>(2 * (h.level - 2)), ' ') << "- [" << h.text << "](#"
             << ids[i] << ")\n";
        }
        md << "\n";
        break;
      case Kind::kParagraph:
        md << b.text << "\n\n";
        break;
      case Kind::kNote:
        md << "<sub>" << b.text << "</sub>\n\n";
        break;
      case Kind::kBullets:
        for (const auto& i : b.items) md << "- " << i << "\n";
        md << "\n";
        break;
      case Kind::kTable:
        mdTable(md, b.table.header, b.table.rows, b.table.right);
        break;
      case Kind::kKeyValues:
        mdTable(md, {"", ""}, b.table.rows, {});
        break;
      case Kind::kFigure: {
        const auto& f = figures_[b.figure];
        md << "![" << f.alt << "](" << f.file << ")\n\n";
        if (!f.caption.empty()) md << "*" << f.caption << "*\n\n";
        break;
      }
    }
  }
  return md.str();
}

std::string Document::html(const std::string& title) const {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>" << htmlEscape(title) << "</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n";
  const std::vector<std::string> ids = anchors();
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const Block& b = blocks_[bi];
    switch (b.kind) {
      case Kind::kHeading:
        h << "<h" << b.level << " id=\"" << ids[bi] << "\">" << inlineHtml(b.text) << "</h" << b.level
          << ">\n";
        break;
      case Kind::kContents: {
        h << "<nav class=\"toc\">\n";
        int depth = 1;  // open <ul> levels; level 2 headings at depth 1
        h << "<ul>\n";
        bool open_item = false;
        for (std::size_t i = 0; i < blocks_.size(); ++i) {
          const Block& x = blocks_[i];
          if (x.kind != Kind::kHeading || x.level < 2 || x.level > b.level) continue;
          const int want = x.level - 1;
          while (depth < want) {
            h << "\n<ul>\n";
            ++depth;
            open_item = false;
          }
          while (depth > want) {
            h << "</li>\n</ul>\n";
            --depth;
          }
          if (open_item) h << "</li>\n";
          h << "<li><a href=\"#" << ids[i] << "\">" << inlineHtml(x.text) << "</a>";
          open_item = true;
        }
        while (depth > 1) {
          h << "</li>\n</ul>\n";
          --depth;
        }
        if (open_item) h << "</li>\n";
        h << "</ul>\n</nav>\n";
        break;
      }
      case Kind::kParagraph:
        h << "<p>" << inlineHtml(b.text) << "</p>\n";
        break;
      case Kind::kNote:
        h << "<p class=\"note\">" << inlineHtml(b.text) << "</p>\n";
        break;
      case Kind::kBullets:
        h << "<ul>\n";
        for (const auto& i : b.items) h << "<li>" << inlineHtml(i) << "</li>\n";
        h << "</ul>\n";
        break;
      case Kind::kTable:
      case Kind::kKeyValues: {
        const bool kv = b.kind == Kind::kKeyValues;
        const auto& right = b.table.right;
        const auto cls = [&](std::size_t i) {
          return (i < right.size() && right[i]) ? std::string(" class=\"r\"") : std::string();
        };
        h << (kv ? "<table class=\"kv\">\n" : "<table>\n");
        if (!kv) {
          h << "<tr>";
          for (std::size_t i = 0; i < b.table.header.size(); ++i)
            h << "<th" << cls(i) << ">" << inlineHtml(b.table.header[i]) << "</th>";
          h << "</tr>\n";
        }
        for (const auto& row : b.table.rows) {
          h << "<tr>";
          for (std::size_t i = 0; i < row.size(); ++i)
            h << "<td" << cls(i) << ">" << inlineHtml(row[i]) << "</td>";
          h << "</tr>\n";
        }
        h << "</table>\n";
        break;
      }
      case Kind::kFigure: {
        const auto& f = figures_[b.figure];
        h << "<figure><img alt=\"" << htmlEscape(f.alt) << "\" src=\"data:image/png;base64,"
          << base64Encode(f.png) << "\">";
        if (!f.caption.empty()) h << "<figcaption>" << inlineHtml(f.caption) << "</figcaption>";
        h << "</figure>\n";
        break;
      }
    }
  }
  h << "</body>\n</html>\n";
  return h.str();
}

std::string base64Encode(const std::vector<unsigned char>& data) {
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const unsigned v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == data.size()) {
    const unsigned v = data[i] << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == data.size()) {
    const unsigned v = (data[i] << 16) | (data[i + 1] << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::vector<unsigned char> base64Decode(const std::string& text) {
  if (text.size() % 4 != 0) throw std::invalid_argument("base64: length is not a multiple of 4");
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<unsigned char> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    int v[4];
    int pad = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text[i + static_cast<std::size_t>(k)];
      if (c == '=' && i + 4 == text.size() && k >= 2) {
        v[k] = 0;
        ++pad;
        continue;
      }
      if (pad > 0) throw std::invalid_argument("base64: data after padding");
      v[k] = value(c);
      if (v[k] < 0) throw std::invalid_argument("base64: character outside the alphabet");
    }
    const unsigned n = (static_cast<unsigned>(v[0]) << 18) | (static_cast<unsigned>(v[1]) << 12) |
                       (static_cast<unsigned>(v[2]) << 6) | static_cast<unsigned>(v[3]);
    out.push_back(static_cast<unsigned char>((n >> 16) & 255));
    if (pad < 2) out.push_back(static_cast<unsigned char>((n >> 8) & 255));
    if (pad < 1) out.push_back(static_cast<unsigned char>(n & 255));
  }
  return out;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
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
        out += c;
    }
  }
  return out;
}

}  // namespace ob::report
