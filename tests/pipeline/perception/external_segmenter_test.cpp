// The external segmenter: the protocol codec, round trips through the C++ peer in both reply
// forms, every failure mode (an exception with the expected text, quickly, never a hang), the
// child killed and reaped, config validation, model-file hashes, and the Python reference clients
// (NumPy; Ultralytics with a stub module). Python tests skip when no python3 with NumPy exists.
#include "pipeline/perception/external_segmenter.hpp"

#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/sha256.hpp"
#include "pipeline/perception/segmenter_factory.hpp"
#include "pipeline/perception/segmenter_protocol.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"
#include "tests/support/helpers.hpp"

namespace ob::perception {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kPeer = OB_SEGMENTER_PEER;
const std::string kToolsDir = OB_TOOLS_SEGMENTERS;
const std::string kFakeUltralytics = OB_FAKE_ULTRALYTICS;

//! An rgb8 image whose red channel is (u + 2 v) % 256, so the peer's class (red % 3) varies.
msgs::Image patternRgb(std::uint32_t w, std::uint32_t h,
                       const std::string& encoding = msgs::encodings::kRgb8) {
  msgs::Image im = msgs::Image::make(w, h, encoding);
  im.header.stamp = msgs::Time::fromNanoseconds(123'000'000);
  for (std::uint32_t v = 0; v < h; ++v) {
    std::uint8_t* row = im.row<std::uint8_t>(v);
    for (std::uint32_t u = 0; u < w; ++u) {
      const auto red = static_cast<std::uint8_t>((u + 2 * v) % 256);
      const auto other = static_cast<std::uint8_t>((7 * u + v) % 256);
      row[3 * u + (encoding == msgs::encodings::kBgr8 ? 2 : 0)] = red;
      row[3 * u + 1] = other;
      row[3 * u + (encoding == msgs::encodings::kBgr8 ? 0 : 2)] = static_cast<std::uint8_t>(255 - other);
    }
  }
  return im;
}

//! The peer's rule: red % 3, background where `depth_invalid`.
msgs::Image expectedClasses(const msgs::Image& rgb, const std::vector<bool>& depth_invalid = {}) {
  msgs::Image c = msgs::Image::make(rgb.width, rgb.height, msgs::encodings::k8UC1);
  const int red = rgb.encoding == msgs::encodings::kBgr8 ? 2 : 0;
  for (std::size_t i = 0; i < c.data.size(); ++i) {
    c.data[i] = static_cast<std::uint8_t>(rgb.data[3 * i + static_cast<std::size_t>(red)] % 3);
    if (!depth_invalid.empty() && depth_invalid[i]) c.data[i] = 2;
  }
  return c;
}

ExternalParams peerParams(const std::string& mode, std::vector<std::string> extra = {}) {
  ExternalParams p;
  p.command = {kPeer, "--mode", mode};
  p.command.insert(p.command.end(), extra.begin(), extra.end());
  // Small timeouts only where the test waits for them: elsewhere a loaded CI box must not turn
  // a slow good frame into a failure (the failures themselves come at once).
  const bool waits = mode == "hang" || mode == "hang-hello" || mode == "no-read";
  p.timeout = waits ? 0.2 : 5.0;
  p.startup_timeout = waits ? 0.2 : 5.0;
  return p;
}

//! The SegmenterProcessError of segmenting `rgb` `frames` times (the earlier frames must succeed).
std::string processErrorOf(ExternalSegmenter& seg, const msgs::Image& rgb, int frames = 1) {
  for (int k = 0; k < frames; ++k) {
    try {
      seg.segment({&rgb, nullptr, nullptr});
    } catch (const SegmenterProcessError& e) {
      if (k + 1 < frames) ADD_FAILURE() << "frame " << k << " failed early: " << e.what();
      return e.what();
    }
  }
  return "<no error>";
}

bool processGone(int pid) { return ::kill(pid, 0) == -1 && errno == ESRCH; }

int openFds() {
  int n = 0;
  for (const auto& e : fs::directory_iterator("/proc/self/fd")) {
    (void)e;
    ++n;
  }
  return n;
}

//! A python3 that can import numpy ("" if none): PATH's first, else /usr/bin/python3.
const std::string& pythonWithNumpy() {
  static const std::string found = [] {
    for (const std::string cand : {"python3", "/usr/bin/python3"}) {
      if (test::runCommand(cand + " -c 'import numpy'").exit_code == 0) return cand;
    }
    return std::string();
  }();
  return found;
}

#define REQUIRE_PYTHON_NUMPY()   \
  if (pythonWithNumpy().empty()) \
  GTEST_SKIP() << "no python3 with numpy (Debian: apt-get install python3-numpy)"

struct TempDir {
  fs::path path;
  TempDir() {
    static int n = 0;
    path = fs::temp_directory_path() / ("ob_ext_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text, bool executable = false) const {
    const fs::path p = path / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    if (executable) fs::permissions(p, fs::perms::owner_all, fs::perm_options::add);
    return p.string();
  }
};

// --- the codec ---------------------------------------------------------------------------------

TEST(SegmenterProtocol, HeaderRoundTripAndBadMagic) {
  std::uint8_t h[protocol::kHeaderBytes];
  protocol::encodeHeader({protocol::kVersion, 5, 1234}, h);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(h), 4), "OBSG");
  const auto back = protocol::decodeHeader(h);
  EXPECT_EQ(back.type, 5);
  EXPECT_EQ(back.length, 1234u);
  h[0] = 'X';
  EXPECT_THROW(protocol::decodeHeader(h), protocol::ProtocolError);
  protocol::encodeHeader({2, 5, 0}, h);
  try {
    protocol::decodeHeader(h);
    ADD_FAILURE() << "version 2 accepted";
  } catch (const protocol::ProtocolError& e) {
    EXPECT_STREQ(e.what(), "expected protocol version 1, got 2");
  }
}

TEST(SegmenterProtocol, InstancesRoundTripAndMalformedResults) {
  Instance a;
  a.seg_class = msgs::SegClass::kTraversable;
  a.class_id = 4;
  a.confidence = 0.25F;
  a.mask_roi = {2, 1, 3, 2};
  a.mask = msgs::Image::make(3, 2, msgs::encodings::k8UC1);
  a.mask.data = {0, 255, 255, 0, 255, 0};
  const auto bytes = protocol::encodeInstancesResult(9, 8, 4, {a});
  const auto r = protocol::decodeResult(protocol::MessageType::kResultInstances, bytes);
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_EQ(r.seq, 9u);
  EXPECT_EQ(r.instances[0].class_id, 4);
  EXPECT_FLOAT_EQ(r.instances[0].confidence, 0.25F);
  EXPECT_EQ(r.instances[0].mask.data, a.mask.data);
  EXPECT_FLOAT_EQ(r.instances[0].box.x1, 3.0F);  // the mask's tight box, not the ROI
  EXPECT_FLOAT_EQ(r.instances[0].box.x2, 5.0F);
  EXPECT_FLOAT_EQ(r.instances[0].box.y2, 3.0F);

  Instance outside = a;
  outside.mask_roi.x = 6;  // 6 + 3 > 8
  EXPECT_THROW(protocol::decodeResult(protocol::MessageType::kResultInstances,
                                      protocol::encodeInstancesResult(9, 8, 4, {outside})),
               protocol::ProtocolError);
  auto truncated = bytes;
  truncated.pop_back();
  EXPECT_THROW(protocol::decodeResult(protocol::MessageType::kResultInstances, truncated),
               protocol::ProtocolError);
  msgs::Image classes = msgs::Image::make(4, 2, msgs::encodings::k8UC1);
  classes.data[3] = 3;
  EXPECT_THROW(protocol::decodeResult(protocol::MessageType::kResultClasses,
                                      protocol::encodeClassesResult(0, classes)),
               protocol::ProtocolError);
  // A size no camera has (here 2^31 + 1 wide, one empty-ROI instance: x + w would overflow an
  // int) is refused before it is used.
  auto huge = protocol::encodeInstancesResult(9, 8, 4, {});
  const std::uint32_t wide = (1u << 31) + 1;
  std::memcpy(huge.data() + 8, &wide, sizeof wide);
  try {
    protocol::decodeResult(protocol::MessageType::kResultInstances, huge);
    FAIL() << "accepted a 2147483649-px wide result";
  } catch (const protocol::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 16384 px a side, got 2147483649x4"), std::string::npos)
        << e.what();
  }
}

TEST(SegmenterProtocol, ReadyIsChecked) {
  const auto r = protocol::decodeReady(
      R"({"protocol": 1, "name": "m", "reply": "instances", "classes": {"grass": "traversable"}})");
  EXPECT_EQ(r.reply, "instances");
  ASSERT_EQ(r.classes.size(), 1u);
  EXPECT_EQ(r.classes[0].second, "traversable");
  EXPECT_THROW(protocol::decodeReady(R"({"protocol": 1, "name": "m", "reply": "masks"})"),
               protocol::ProtocolError);
  EXPECT_THROW(
      protocol::decodeReady(R"({"protocol": 1, "name": "m", "reply": "classes", "classes": {"a": "road"}})"),
      protocol::ProtocolError);
  EXPECT_THROW(protocol::decodeReady("not json"), protocol::ProtocolError);
}

// --- round trips through the C++ peer -----------------------------------------------------------

TEST(ExternalSegmenter, ClassImageRoundTripWithDepthAndHandshake) {
  ExternalParams p = peerParams("ok-classes");
  p.send_depth = true;
  p.seed = 7;
  p.latency = 0.033;
  ExternalSegmenter seg(p);
  EXPECT_EQ(seg.name(), "external");
  EXPECT_TRUE(seg.usesDepth());
  msgs::CameraInfo info;
  info.k[0] = 100.0;
  info.k[4] = 100.0;
  seg.setCameraInfo(info);

  const msgs::Image rgb = patternRgb(64, 48);
  msgs::Image depth = msgs::Image::make(64, 48, msgs::encodings::k32FC1);
  std::vector<bool> invalid(64 * 48, false);
  for (std::uint32_t v = 0; v < 48; ++v) {
    for (std::uint32_t u = 0; u < 64; ++u) {
      const bool sky = v < 10;
      depth.row<float>(v)[u] = sky ? std::numeric_limits<float>::quiet_NaN() : 2.0F;
      invalid[v * 64 + u] = sky;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const Segmentation s = seg.segment({&rgb, &depth, nullptr});
    EXPECT_EQ(s.classes.data, expectedClasses(rgb, invalid).data) << "frame " << k;
    EXPECT_EQ(s.header.stamp, rgb.header.stamp);
    EXPECT_EQ(s.latency, msgs::Duration::fromSeconds(0.033));
    EXPECT_FALSE(s.instances.empty());
    for (const auto& inst : s.instances) EXPECT_FLOAT_EQ(inst.confidence, 1.0F);  // none in a class image
    // The instances cover what the class image says (min_instance_area 1).
    EXPECT_EQ(composeClassImage(64, 48, s.instances).data, s.classes.data);
  }
  EXPECT_EQ(seg.childName(), "cpp-peer 64x48 depth=yes fx=100 seed=7");
  EXPECT_EQ(seg.replyForm(), "classes");
  EXPECT_EQ(seg.stats().frames, 3u);
  EXPECT_GT(seg.stats().total_s, 0.0);
  EXPECT_GE(seg.stats().max_s, seg.stats().mean_s());
}

TEST(ExternalSegmenter, Depth16UC1ZeroIsNoReturnAndBgrIsSwapped) {
  ExternalParams p = peerParams("ok-classes");
  p.send_depth = true;
  ExternalSegmenter seg(p);
  const msgs::Image bgr = patternRgb(32, 20, msgs::encodings::kBgr8);
  msgs::Image depth = msgs::Image::make(32, 20, msgs::encodings::k16UC1);
  std::vector<bool> invalid(32 * 20);
  for (std::size_t i = 0; i < invalid.size(); ++i) {
    invalid[i] = i % 5 == 0;
    reinterpret_cast<std::uint16_t*>(depth.data.data())[i] = invalid[i] ? 0 : 1500;
  }
  EXPECT_EQ(seg.segment({&bgr, &depth, nullptr}).classes.data, expectedClasses(bgr, invalid).data);
}

TEST(ExternalSegmenter, InstanceRepliesComposeTheSameClassImage) {
  ExternalSegmenter seg(peerParams("ok-instances"));
  const msgs::Image rgb = patternRgb(64, 48);
  const Segmentation s = seg.segment({&rgb, nullptr, nullptr});
  EXPECT_EQ(seg.replyForm(), "instances");
  EXPECT_EQ(s.classes.data, expectedClasses(rgb).data);
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[0].seg_class, msgs::SegClass::kTraversable);
  EXPECT_FLOAT_EQ(s.instances[0].confidence, 0.75F);
  EXPECT_EQ(s.instances[0].class_id, 1);
  EXPECT_EQ(s.instances[1].seg_class, msgs::SegClass::kObstacle);
  EXPECT_FLOAT_EQ(s.instances[1].confidence, 0.5F);
}

TEST(ExternalSegmenter, EveryImageMustHaveTheHandshakeSize) {
  ExternalSegmenter seg(peerParams("ok-classes"));
  const msgs::Image a = patternRgb(32, 20), b = patternRgb(16, 20);
  seg.segment({&a, nullptr, nullptr});
  EXPECT_EQ(test::errorOf([&] {
              seg.segment({&b, nullptr, nullptr});
            }),
            "external segmenter: expected every image at the handshake's size 32x20, got 16x20");
}

// --- failures ------------------------------------------------------------------------------------

struct FailureCase {
  std::string mode;
  std::vector<std::string> extra;
  int frames;  // the failing frame is the last
  std::string expected;
};

class ExternalSegmenterFailure : public testing::TestWithParam<FailureCase> {};

TEST_P(ExternalSegmenterFailure, ThrowsNamingWhatHappenedQuickly) {
  const FailureCase& c = GetParam();
  ExternalSegmenter seg(peerParams(c.mode, c.extra));
  const msgs::Image rgb = patternRgb(1024, 768);  // 2.4 MB: more than a pipe holds (1 MiB)
  const auto t0 = Clock::now();
  const std::string message = processErrorOf(seg, rgb, c.frames);
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_NE(message.find(c.expected), std::string::npos)
      << "message: " << message << "\nexpected: " << c.expected;
  EXPECT_EQ(message.rfind("external segmenter '" + kPeer + " --mode " + c.mode, 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_LT(elapsed, 3.0) << message;
  // Failed for good: the same error again, at once, without a child.
  const auto t1 = Clock::now();
  EXPECT_EQ(processErrorOf(seg, rgb), message);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t1).count(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(
    Modes, ExternalSegmenterFailure,
    testing::Values(
        FailureCase{"exit-after",
                    {"--frames", "1"},
                    2,
                    "closed its stdout (exited with status 3) while the harness waited for RESULT of frame 1 "
                    "(last stderr line: 'segmenter_peer: giving up after 1 frames')"},
        FailureCase{"crash", {"--frames", "0"}, 1, "(killed by signal 6)"},
        FailureCase{
            "hang-hello",
            {},
            1,
            "timed out after 0.2 s waiting for READY (last stderr line: 'segmenter_peer: mode hang-hello')"},
        FailureCase{"hang", {}, 1, "timed out after 0.2 s waiting for RESULT of frame 0"},
        FailureCase{
            "no-read", {}, 1, "timed out after 0.2 s writing FRAME 0 (the child does not read its stdin)"},
        FailureCase{
            "garbage",
            {},
            1,
            "sent a malformed message instead of RESULT of frame 0: expected a message starting with the "
            "magic 'OBSG', got bytes 54 72 61 63"},
        FailureCase{"wrong-size", {}, 1, "sent a 512x384 RESULT of frame 0, expected 1024x768"},
        FailureCase{"wrong-seq", {}, 1, "sent the RESULT of frame 1, expected frame 0"},
        FailureCase{"bad-class",
                    {},
                    1,
                    "sent a malformed RESULT of frame 0: RESULT_CLASSES: pixel 393216: expected a class 0, 1 "
                    "or 2, got 7"},
        FailureCase{
            "error-message", {}, 1, "sent ERROR instead of RESULT of frame 0: model exploded: out of memory"},
        FailureCase{"ok-classes", {"--bogus"}, 1, "(exited with status 2)"}),
    [](const testing::TestParamInfo<FailureCase>& info) {
      std::string n;
      for (char ch : info.param.mode) n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return n;
    });

TEST(ExternalSegmenter, ACommandThatCannotStartIsAProcessError) {
  TempDir dir;
  const std::string not_exec = dir.write("seg.sh", "#!/bin/sh\n");
  ExternalParams p;
  p.command = {not_exec};
  ExternalSegmenter seg(p);
  const msgs::Image rgb = patternRgb(8, 8);
  EXPECT_EQ(processErrorOf(seg, rgb), "external segmenter '" + not_exec + "': could not be started: exec " +
                                          not_exec + ": Permission denied");
  p.command = {"ob-no-such-segmenter"};
  ExternalSegmenter missing(p);
  EXPECT_EQ(processErrorOf(missing, rgb),
            "external segmenter 'ob-no-such-segmenter': could not be started: 'ob-no-such-segmenter' not "
            "found on PATH");
}

TEST(ExternalSegmenter, StderrGoesToTheCallbackAndNeverBlocksTheChild) {
  std::vector<std::string> lines;
  ExternalParams p = peerParams("stderr-spam");
  p.timeout = 5.0;
  ExternalSegmenter seg(p, [&](const std::string& l) { lines.push_back(l); });
  const msgs::Image rgb = patternRgb(64, 48);
  for (int k = 0; k < 2; ++k)
    EXPECT_EQ(seg.segment({&rgb, nullptr, nullptr}).classes.data, expectedClasses(rgb).data);
  ASSERT_GE(lines.size(), 2u * 2000u);
  EXPECT_EQ(lines.front(), "segmenter_peer: mode stderr-spam");
  EXPECT_NE(seg.lastStderrLine().find("frame 1 spam line 1999"), std::string::npos) << seg.lastStderrLine();
}

TEST(ExternalSegmenter, DestroyingKillsAndReapsTheChildWithoutLeakingFds) {
  const int fds_before = openFds();
  int pid = -1;
  const auto t0 = Clock::now();
  {
    ExternalSegmenter seg(peerParams("ignore-term"));
    const msgs::Image rgb = patternRgb(16, 8);
    seg.segment({&rgb, nullptr, nullptr});
    pid = seg.childPid();
    ASSERT_GT(pid, 0);
    EXPECT_FALSE(processGone(pid));
  }
  EXPECT_TRUE(processGone(pid)) << "pid " << pid << " is still there (a zombie?)";
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 3.0);
  {
    ExternalSegmenter polite(peerParams("ok-classes"));  // exits 0 on BYE
    const msgs::Image rgb = patternRgb(16, 8);
    polite.segment({&rgb, nullptr, nullptr});
    pid = polite.childPid();
  }
  EXPECT_TRUE(processGone(pid));
  {
    ExternalSegmenter hung(peerParams("hang"));
    const msgs::Image rgb = patternRgb(16, 8);
    processErrorOf(hung, rgb);
    pid = hung.childPid();
  }
  EXPECT_TRUE(processGone(pid));
  EXPECT_EQ(openFds(), fds_before);
}

// --- config -------------------------------------------------------------------------------------

std::string configError(const std::string& dir, const std::string& external_yaml,
                        const std::string& backend = "external") {
  const std::string file = dir + "/params.yaml";
  std::ofstream(file) << "perception:\n  ros__parameters:\n    segmenter: " << backend << "\n    external:\n"
                      << external_yaml;
  return test::errorOf([&] {
    const YamlParams params = YamlParams::loadFile(file);
    SegmenterConfig::fromParams(params.child("perception").child("ros__parameters"), dir);
  });
}

TEST(ExternalSegmenterConfig, ReadsResolvesAndValidates) {
  TempDir dir;
  const std::string d = dir.path.string();
  dir.write("seg/run.sh", "#!/bin/sh\n", true);
  dir.write("seg/best.pt", "weights");
  const std::string file = dir.write("params.yaml", R"(perception:
  ros__parameters:
    segmenter: external
    external:
      command: ["seg/run.sh", "--weights", "seg/best.pt"]
      model_files: ["seg/best.pt"]
      timeout: 2.5
      startup_timeout: 40
      latency: 0.033
      send_depth: true
)");
  const YamlParams params = YamlParams::loadFile(file);
  const auto c = SegmenterConfig::fromParams(params.child("perception").child("ros__parameters"), d);
  EXPECT_EQ(c.backend, "external");
  EXPECT_EQ(c.external.command,
            (std::vector<std::string>{fs::absolute(d + "/seg/run.sh").lexically_normal().string(),
                                      "--weights", "seg/best.pt"}));
  EXPECT_EQ(c.external.model_files, std::vector<std::string>{d + "/seg/best.pt"});
  EXPECT_EQ(c.external.working_dir, d);
  EXPECT_DOUBLE_EQ(c.external.timeout, 2.5);
  EXPECT_DOUBLE_EQ(c.external.startup_timeout, 40.0);
  EXPECT_DOUBLE_EQ(c.external.latency, 0.033);
  EXPECT_TRUE(c.external.send_depth);
  const auto seg = makeSegmenter(c);
  EXPECT_EQ(seg->name(), "external");
  EXPECT_TRUE(seg->usesDepth());
  const auto& names = segmenterBackends();
  EXPECT_NE(std::find(names.begin(), names.end(), "external"), names.end());

  // A bare name on PATH is kept bare (execv looks it up at start).
  EXPECT_EQ(configError(d, "      command: [sh, -c, 'exit 0']\n"), test::kNoError);
}

TEST(ExternalSegmenterConfig, BadInputIsOneLineNamingFileLineAndKey) {
  TempDir dir;
  const std::string d = dir.path.string();
  const std::string f = d + "/params.yaml";
  const std::string key = "perception.ros__parameters.external.";
  dir.write("plain.txt", "not executable");
  EXPECT_EQ(configError(d, "      command: [./missing.sh]\n"),
            f + ":5: " + key + "command: expected an executable file at " + d + "/./missing.sh, got a list");
  EXPECT_EQ(configError(d, "      command: [./plain.txt]\n"),
            f + ":5: " + key + "command: expected an executable file at " + d + "/./plain.txt, got a list");
  EXPECT_EQ(configError(d, "      command: [ob-no-such-program-on-path]\n"),
            f + ":5: " + key +
                "command: expected 'ob-no-such-program-on-path' on PATH (a file beside the params file is "
                "./ob-no-such-program-on-path), got a list");
  EXPECT_EQ(configError(d, "      command: []\n"),
            f + ":5: " + key +
                "command: expected a non-empty list of strings (the program and its arguments), got a list");
  EXPECT_EQ(
      configError(d, "      timeout: 5\n"),
      f + ":5: " + key + "command: expected a non-empty list of strings (the program and its arguments)");
  EXPECT_EQ(configError(d, "      command: \"python3 seg.py\"\n"),
            f + ":5: " + key + "command: expected a list of strings, got \"python3 seg.py\"");
  EXPECT_EQ(configError(d, "      command: [sh]\n      model_files: [best.pt]\n"),
            f + ":6: " + key + "model_files: expected a regular file at " + d + "/best.pt, got a list");
  EXPECT_EQ(configError(d, "      command: [sh]\n      model_files: [.]\n"),
            f + ":6: " + key + "model_files: expected a regular file at " + d + "/., got a list");
  EXPECT_EQ(configError(d, "      command: [sh]\n      timeout: 0\n"),
            f + ":6: " + key + "timeout: expected a number in [0.001, 3600], got \"0\"");
  EXPECT_NE(
      configError(d, "      command: [sh]\n      send_depth: maybe\n").find(key + "send_depth: expected"),
      std::string::npos);
  // Another back-end: the files of an unused external section are not checked (types are).
  EXPECT_EQ(configError(d, "      command: [./missing.sh]\n", "oracle"), test::kNoError);
  EXPECT_NE(configError(d, "      command: 3\n", "oracle").find("expected a list of strings"),
            std::string::npos);
}

TEST(ExternalSegmenterConfig, ModelFileHashesAndIdentityFollowTheBytes) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");

  TempDir dir;
  ExternalParams p;
  p.command = {"/usr/bin/python3", "seg.py", "--weights", "best.pt"};
  p.model_files = {dir.write("best.pt", "abc")};
  EXPECT_EQ(
      modelFileHashes(p),
      std::vector<std::string>{p.model_files[0] +
                               " sha256:ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"});
  const std::string before = externalSegmenterIdentity(p);
  EXPECT_EQ(before,
            "external: python3 seg.py --weights best.pt; best.pt "
            "sha256:ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  dir.write("best.pt", "abd");
  EXPECT_NE(externalSegmenterIdentity(p), before);
  p.model_files = {(dir.path / "gone.pt").string()};
  EXPECT_NE(test::errorOf([&] { externalSegmenterIdentity(p); }).find("gone.pt: expected a readable file"),
            std::string::npos);
}

// --- the Python reference clients ----------------------------------------------------------------

double iouOf(const msgs::Image& a, const msgs::Image& b, msgs::SegClass c) {
  std::size_t inter = 0, uni = 0;
  const auto v = static_cast<std::uint8_t>(c);
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    inter += a.data[i] == v && b.data[i] == v;
    uni += a.data[i] == v || b.data[i] == v;
  }
  return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

TEST(NumpySegmenterClient, SegmentsASyntheticFrameSanelyAndDeterministically) {
  REQUIRE_PYTHON_NUMPY();
  const test::SyntheticFrame f = test::makeSyntheticFrame({320, 200}, 11);
  auto run = [&] {
    ExternalParams p;
    p.command = {pythonWithNumpy(), "-B", "numpy_segmenter.py"};  // -B: no __pycache__ in the tree
    p.working_dir = kToolsDir;
    p.send_depth = true;
    p.timeout = 20.0;
    ExternalSegmenter seg(p);
    seg.setCameraInfo(f.camera_info);
    Segmentation s = seg.segment({&f.rgb, &f.depth, nullptr});
    EXPECT_EQ(seg.childName(), "numpy-colour-depth");
    return s;
  };
  const Segmentation a = run(), b = run();
  EXPECT_EQ(a.classes.data, b.classes.data) << "not deterministic";
  const msgs::Image truth = segClassesOfLabels(f.labels);
  const double trav = iouOf(a.classes, truth, msgs::SegClass::kTraversable);
  const double obst = iouOf(a.classes, truth, msgs::SegClass::kObstacle);
  const double back = iouOf(a.classes, truth, msgs::SegClass::kBackground);
  std::printf("numpy_segmenter on synthetic frame 11: IoU traversable %.3f obstacle %.3f background %.3f\n",
              trav, obst, back);
  // Sane, not good: better than chance on each class.
  EXPECT_GT(trav, 0.25);
  EXPECT_GT(obst, 0.15);
  EXPECT_GT(back, 0.5);
}

ExternalParams ultralyticsParams(const std::string& weights, std::vector<std::string> args) {
  ExternalParams p;
  // -B: no __pycache__ in the source tree.
  p.command = {"env", "PYTHONPATH=" + kFakeUltralytics, pythonWithNumpy(), "-B"};
  p.command.insert(p.command.end(), {kToolsDir + "/ultralytics_segmenter.py", "--weights", weights});
  p.command.insert(p.command.end(), args.begin(), args.end());
  p.working_dir = kToolsDir;
  p.timeout = 20.0;
  p.startup_timeout = 20.0;
  return p;
}

TEST(UltralyticsSegmenterClient, MapsClassesAndRepliesInstancesWithTheStubModule) {
  REQUIRE_PYTHON_NUMPY();
  TempDir dir;
  const std::string weights = dir.write("best.pt", "not really weights");
  std::vector<std::string> lines;
  auto seg = std::make_unique<ExternalSegmenter>(
      ultralyticsParams(weights, {"--conf", "0.3", "--imgsz", "320", "--map", "grass=traversable", "--map",
                                  "trunk=obstacle"}),
      [&](const std::string& l) { lines.push_back(l); });
  // Left half blue (the stub's "grass" where BGR index 0 > 128), bottom-right red ("trunk").
  msgs::Image rgb = msgs::Image::make(40, 30, msgs::encodings::kRgb8);
  msgs::Image expected = msgs::Image::make(40, 30, msgs::encodings::k8UC1);
  for (std::uint32_t v = 0; v < 30; ++v) {
    for (std::uint32_t u = 0; u < 40; ++u) {
      std::uint8_t* px = rgb.row<std::uint8_t>(v) + 3 * u;
      std::uint8_t& e = expected.row<std::uint8_t>(v)[u];
      e = 2;
      if (u < 20) px[2] = 255, e = 1;
      if (u >= 30 && v >= 15) px[0] = 255, e = 0;
    }
  }
  const Segmentation s = seg->segment({&rgb, nullptr, nullptr});
  EXPECT_EQ(s.classes.data, expected.data);
  ASSERT_EQ(s.instances.size(), 2u);  // "sky" is not mapped: dropped
  EXPECT_EQ(s.instances[0].seg_class, msgs::SegClass::kTraversable);
  EXPECT_FLOAT_EQ(s.instances[0].confidence, 0.9F);
  EXPECT_EQ(s.instances[0].class_id, 1);
  EXPECT_EQ(s.instances[1].seg_class, msgs::SegClass::kObstacle);
  EXPECT_FLOAT_EQ(s.instances[1].confidence, 0.6F);
  EXPECT_EQ(seg->childName(), "ultralytics best.pt");
  EXPECT_EQ(seg->replyForm(), "instances");
  seg.reset();  // stderr is read to its end when the child is gone
  bool predicted = false;
  for (const auto& l : lines)
    predicted |= l ==
                 "fake-ultralytics predict: conf=0.3 device=cpu imgsz=320 iou=0.7 max_det=300 "
                 "retina_masks=True verbose=False";
  EXPECT_TRUE(predicted) << "no predict line with the arguments in stderr";
}

TEST(UltralyticsSegmenterClient, BadArgumentsAndClassesFailTheRunNamingThem) {
  REQUIRE_PYTHON_NUMPY();
  TempDir dir;
  const std::string weights = dir.write("best.pt", "x");
  const msgs::Image rgb = patternRgb(16, 8);
  {
    ExternalSegmenter seg(ultralyticsParams(weights, {"--map", "grass=road"}));
    const std::string m = processErrorOf(seg, rgb);
    EXPECT_NE(m.find("(exited with status 2)"), std::string::npos) << m;
    EXPECT_NE(m.find("--map: expected NAME=traversable|obstacle|background, got 'grass=road'"),
              std::string::npos)
        << m;
  }
  {
    ExternalSegmenter seg(ultralyticsParams(weights, {"--map", "weed=traversable"}));
    const std::string m = processErrorOf(seg, rgb);
    EXPECT_NE(m.find("sent ERROR instead of READY: ValueError: --map weed: the model has no such class (its "
                     "classes: 0=trunk, 1=grass, 2=sky)"),
              std::string::npos)
        << m;
  }
  {
    ExternalSegmenter seg(ultralyticsParams(dir.path.string() + "/missing.pt", {}));
    const std::string m = processErrorOf(seg, rgb);
    EXPECT_NE(m.find("--weights: expected a model file"), std::string::npos) << m;
  }
  {
    // Without the stub on PYTHONPATH: ultralytics is not installed here.
    ExternalParams p = ultralyticsParams(weights, {});
    p.command = {pythonWithNumpy(), "-B", kToolsDir + "/ultralytics_segmenter.py", "--weights", weights};
    ExternalSegmenter seg(p);
    const std::string m = processErrorOf(seg, rgb);
    if (m.find("ultralytics is not installed") == std::string::npos)
      GTEST_SKIP() << "a real ultralytics is installed: " << m;
  }
}

}  // namespace
}  // namespace ob::perception
