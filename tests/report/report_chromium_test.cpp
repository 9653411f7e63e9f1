// report.html as a user opens it: headless Chromium loads it, every <img> must decode and the
// console must stay silent. Skipped where /usr/bin/chromium is not installed, except where
// OB_REQUIRE_CHROMIUM=1 (CI, .ci/run): there a missing browser fails the test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "report/report.hpp"
#include "tests/runner/support/synthetic_results.hpp"
#include "tests/support/helpers.hpp"

namespace ob::report {
namespace {

namespace fs = std::filesystem;
constexpr const char* kChromium = "/usr/bin/chromium";

//! CI sets OB_REQUIRE_CHROMIUM=1: a missing browser is then a failure, not a skip.
bool chromiumRequired() {
  const char* v = std::getenv("OB_REQUIRE_CHROMIUM");
  return v && std::string(v) == "1";
}
#define OB_NEED_CHROMIUM()                                                                        \
  do {                                                                                            \
    if (!fs::exists(kChromium)) {                                                                 \
      if (chromiumRequired()) FAIL() << kChromium << " is not installed (OB_REQUIRE_CHROMIUM=1)"; \
      GTEST_SKIP() << kChromium << " is not installed";                                           \
    }                                                                                             \
  } while (0)

// Appended to a copy of the page (the report itself has no script). After `load`, an image is
// broken when Chromium could not read it (not complete, or no size: bad base64, not a PNG) or
// when its PNG bytes do not hold together: signature, every chunk's CRC-32, IHDR first, IEND
// last. <img> takes its size from the header alone and decode() does not settle in --dump-dom
// mode, so the CRCs are what catch corruption inside the image data; everything is synchronous,
// so the result is in the DOM that --dump-dom prints.
constexpr const char* kProbe = R"(<script>
(function () {
  var table = [];
  for (var n = 0; n < 256; n++) {
    var c = n;
    for (var k = 0; k < 8; k++) c = (c & 1) ? (0xEDB88320 ^ (c >>> 1)) : (c >>> 1);
    table.push(c >>> 0);
  }
  function crc(bytes, from, to) {
    var c = 0xFFFFFFFF;
    for (var i = from; i < to; i++) c = table[(c ^ bytes[i]) & 0xFF] ^ (c >>> 8);
    return (c ^ 0xFFFFFFFF) >>> 0;
  }
  function pngIntact(src) {
    var comma = src.indexOf(',');
    var bin;
    try { bin = atob(src.slice(comma + 1)); } catch (e) { return false; }
    var b = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) b[i] = bin.charCodeAt(i);
    var sig = [137, 80, 78, 71, 13, 10, 26, 10];
    for (var s = 0; s < 8; s++) if (b[s] !== sig[s]) return false;
    var at = 8, first = true, type = '';
    while (at + 12 <= b.length) {
      var len = ((b[at] << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3]) >>> 0;
      type = String.fromCharCode(b[at + 4], b[at + 5], b[at + 6], b[at + 7]);
      if (first && type !== 'IHDR') return false;
      first = false;
      var end = at + 8 + len;
      if (end + 4 > b.length) return false;
      var stored = ((b[end] << 24) | (b[end + 1] << 16) | (b[end + 2] << 8) | b[end + 3]) >>> 0;
      if (crc(b, at + 4, end) !== stored) return false;
      at = end + 4;
    }
    return type === 'IEND' && at === b.length;
  }
  window.addEventListener('load', function () {
    var imgs = Array.prototype.slice.call(document.images);
    var broken = imgs.filter(function (i) {
      return !(i.complete && i.naturalWidth > 0 && i.naturalHeight > 0) || !pngIntact(i.src);
    });
    var pre = document.createElement('pre');
    pre.id = 'ob-probe';
    pre.textContent = 'images=' + imgs.length + ' broken=' + broken.length + ' first_broken=' +
                      (broken.length ? broken[0].alt : '');
    document.body.appendChild(pre);
  });
})();
</script>)";

struct PageCheck {
  int images = -1;
  int broken = -1;
  std::string first_broken;
  std::vector<std::string> console;  //!< console lines Chromium logged
  std::string diagnostics;
};

PageCheck loadInChromium(const std::string& html_path, const std::string& work) {
  std::string html = test::slurp(html_path);
  const auto end = html.rfind("</body>");
  html.insert(end == std::string::npos ? html.size() : end, kProbe);
  const std::string probe_path = work + "/probe.html";
  std::ofstream(probe_path) << html;
  const std::string cmd =
      std::string("timeout 120 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --user-data-dir=" +
      work + "/profile --enable-logging=stderr --v=0 --virtual-time-budget=2000 --dump-dom file://" +
      probe_path;
  const auto r = test::runCommand(cmd);
  PageCheck c;
  c.diagnostics = "exit " + std::to_string(r.exit_code) + "\n" + r.err.substr(0, 4000);
  std::smatch m;
  if (std::regex_search(r.out, m, std::regex("images=(\\d+) broken=(\\d+) first_broken=([^<]*)<"))) {
    c.images = std::stoi(m[1]);
    c.broken = std::stoi(m[2]);
    c.first_broken = m[3];
  }
  std::istringstream err(r.err);
  for (std::string line; std::getline(err, line);) {
    if (line.find(":CONSOLE") != std::string::npos) c.console.push_back(line);
  }
  return c;
}

TEST(ReportInChromium, EveryImageDecodesAndTheConsoleIsSilent) {
  OB_NEED_CHROMIUM();
  const std::string dir = test::exampleFolder("chromium_ok");
  const auto out = writeReport(dir, {});
  const auto c = loadInChromium(out.html_path, dir);
  ASSERT_GE(c.images, 0) << "the probe did not run:\n" << c.diagnostics;
  EXPECT_EQ(c.images, static_cast<int>(out.figure_paths.size()));
  EXPECT_EQ(c.broken, 0) << "first broken image: " << c.first_broken;
  for (const auto& l : c.console) ADD_FAILURE() << "console: " << l;
}

// The page in a 1400 px window: no table wider than the text column (the Table I table was), no
// horizontal scroll bar, and every table-of-contents link has its target.
constexpr const char* kLayoutProbe = R"(<script>
window.addEventListener('load', function () {
  var body = document.body.getBoundingClientRect();
  var tables = Array.prototype.slice.call(document.querySelectorAll('table'));
  var wide = tables.filter(function (t) {
    var r = t.getBoundingClientRect();
    return r.right > body.right + 1 || t.scrollWidth > t.clientWidth + 1;
  });
  var links = Array.prototype.slice.call(document.querySelectorAll('nav.toc a'));
  var dangling = links.filter(function (a) { return !document.getElementById(a.getAttribute('href').slice(1)); });
  var pre = document.createElement('pre');
  pre.id = 'ob-layout';
  pre.textContent = 'tables=' + tables.length + ' wide=' + wide.length + ' page=' +
      document.documentElement.scrollWidth + ' window=' + window.innerWidth + ' toc=' + links.length +
      ' dangling=' + dangling.length + ' first_wide=' +
      (wide.length ? wide[0].querySelector('th,td').textContent : '') + '|';
  document.body.appendChild(pre);
});
</script>)";

TEST(ReportInChromium, TablesFitA1400PxWindow) {
  OB_NEED_CHROMIUM();
  const std::string dir = test::exampleFolder("chromium_layout");
  const auto out = writeReport(dir, {});
  std::string html = test::slurp(out.html_path);
  html.insert(html.rfind("</body>"), kLayoutProbe);
  const std::string probe = dir + "/layout.html";
  std::ofstream(probe) << html;
  const auto r = test::runCommand(
      std::string("timeout 120 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
      " --disable-component-update --disable-sync --hide-scrollbars --window-size=1400,1000 "
      "--user-data-dir=" +
      dir + "/profile --virtual-time-budget=2000 --dump-dom file://" + probe);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m,
                                std::regex("tables=(\\d+) wide=(\\d+) page=(\\d+) window=(\\d+) toc=(\\d+) "
                                           "dangling=(\\d+) first_wide=([^|]*)\\|")))
      << "the probe did not run: exit " << r.exit_code << "\n"
      << r.err.substr(0, 2000);
  EXPECT_GE(std::stoi(m[1]), 10);
  EXPECT_EQ(std::stoi(m[2]), 0) << "first table too wide: " << m[7];
  EXPECT_EQ(m[4], "1400");
  EXPECT_LE(std::stoi(m[3]), 1400) << "the page scrolls sideways";
  EXPECT_GE(std::stoi(m[5]), 10);
  EXPECT_EQ(std::stoi(m[6]), 0) << "table-of-contents links without a target";
}

TEST(ReportInChromium, ABrokenBase64ImageIsCaught) {
  OB_NEED_CHROMIUM();
  const std::string dir = test::exampleFolder("chromium_broken");
  const auto out = writeReport(dir, {});
  // Corrupt the middle of the first image: still valid base64, no longer a valid PNG.
  std::string html = test::slurp(out.html_path);
  const std::size_t at = html.find("base64,") + 7 + 400;
  for (std::size_t i = 0; i < 64; ++i) html[at + i] = html[at + i] == 'A' ? 'B' : 'A';
  const std::string broken = dir + "/broken.html";
  std::ofstream(broken) << html;
  const auto c = loadInChromium(broken, dir);
  ASSERT_GE(c.images, 0) << "the probe did not run:\n" << c.diagnostics;
  EXPECT_EQ(c.broken, 1);
  EXPECT_EQ(c.first_broken, "Aborted-goal rate per scenario and variant");
}

}  // namespace
}  // namespace ob::report
