#include "pipeline/perception/external_segmenter.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "common/child_process.hpp"
#include "common/error.hpp"
#include "common/sha256.hpp"
#include "pipeline/perception/segmenter_protocol.hpp"

namespace ob::perception {
namespace {

using Clock = std::chrono::steady_clock;
using protocol::MessageType;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::string secondsText(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

//! `path` as given when absolute or `base_dir` is empty, else under `base_dir`.
std::string resolveAgainst(const std::string& path, const std::string& base_dir) {
  const std::filesystem::path p(path);
  return p.is_absolute() || base_dir.empty() ? path : (std::filesystem::path(base_dir) / p).string();
}

bool isRegularFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

void ExternalParams::validate() const {
  if (command.empty()) throw UserError("external: command: expected a non-empty list of strings, got none");
  if (!(timeout > 0.0))
    throw UserError("external: timeout: expected > 0 [s], got " + std::to_string(timeout));
  if (!(startup_timeout > 0.0))
    throw UserError("external: startup_timeout: expected > 0 [s], got " + std::to_string(startup_timeout));
  if (!(latency >= 0.0))
    throw UserError("external: latency: expected >= 0 [s], got " + std::to_string(latency));
  if (min_instance_area < 1)
    throw UserError("external: min_instance_area: expected >= 1, got " + std::to_string(min_instance_area));
}

ExternalParams ExternalParams::fromYaml(const YamlParams& p, const std::string& base_dir, bool check_files) {
  ExternalParams e;
  // Relative paths mean what they mean in the file that wrote them: the params file (base_dir),
  // or a scenario whose `pipeline:` section overrides the key.
  const auto dirOf = [&](const std::string& key) {
    if (!p.has(key)) return base_dir;
    const std::string file = p.fileOf(p.keyPath(key));
    return file.empty() || file == p.file() ? base_dir : std::filesystem::path(file).parent_path().string();
  };
  const std::string command_dir = dirOf("command");
  const std::string model_dir = dirOf("model_files");
  e.working_dir = command_dir;
  e.command = p.getList<std::string>("command", {});
  e.model_files = p.getList<std::string>("model_files", {});
  e.timeout = p.getInRange("timeout", e.timeout, 1e-3, 3600.0);
  e.startup_timeout = p.getInRange("startup_timeout", e.startup_timeout, 1e-3, 3600.0);
  e.latency = p.getInRange("latency", e.latency, 0.0, 60.0);
  e.send_depth = p.get<bool>("send_depth", e.send_depth);
  e.min_instance_area = p.getInRange("min_instance_area", e.min_instance_area, 1, 1 << 24);
  e.seed = p.get<unsigned long long>("seed", e.seed);
  p.rejectUnknownKeys();
  if (!check_files) return e;

  if (e.command.empty()) p.fail("command", "a non-empty list of strings (the program and its arguments)");
  if (e.command[0].empty()) p.fail("command", "a program as its first entry, got an empty string");
  if (e.command[0].find('/') == std::string::npos) {
    if (findExecutable(e.command[0]).empty())
      p.fail("command",
             "'" + e.command[0] + "' on PATH (a file beside the params file is ./" + e.command[0] + ")");
  } else {
    const std::string exe = resolveAgainst(e.command[0], command_dir);
    if (!isRegularFile(exe) || ::access(exe.c_str(), X_OK) != 0)
      p.fail("command", "an executable file at " + exe);
    e.command[0] = std::filesystem::absolute(exe).lexically_normal().string();
  }
  for (auto& f : e.model_files) {
    const std::string path = resolveAgainst(f, model_dir);
    if (!isRegularFile(path)) p.fail("model_files", "a regular file at " + path);
    f = path;
  }
  return e;
}

std::vector<std::string> modelFileHashes(const ExternalParams& params) {
  std::vector<std::string> out;
  for (const auto& f : params.model_files) out.push_back(f + " sha256:" + sha256OfFile(f));
  return out;
}

std::string externalSegmenterIdentity(const ExternalParams& params) {
  std::string s = "external:";
  for (std::size_t i = 0; i < params.command.size(); ++i)
    s += " " + (i == 0 ? std::filesystem::path(params.command[0]).filename().string() : params.command[i]);
  for (const auto& f : params.model_files)
    s += "; " + std::filesystem::path(f).filename().string() + " sha256:" + sha256OfFile(f);
  return s;
}

ExternalSegmenter::ExternalSegmenter(ExternalParams params,
                                     std::function<void(const std::string&)> on_stderr_line)
    : params_(std::move(params)), on_stderr_line_(std::move(on_stderr_line)) {
  params_.validate();
}

ExternalSegmenter::~ExternalSegmenter() {
  if (!child_) return;
  if (!failure_) {
    // A polite goodbye: BYE, then EOF; ChildProcess's destructor waits, then kills.
    std::uint8_t h[protocol::kHeaderBytes];
    protocol::encodeHeader({protocol::kVersion, static_cast<std::uint16_t>(MessageType::kBye), 0}, h);
    child_->writeAll(h, sizeof h, after(0.1));
  }
  child_.reset();
}

void ExternalSegmenter::setCameraInfo(const msgs::CameraInfo& info) { camera_info_ = info; }

int ExternalSegmenter::childPid() const { return child_ ? static_cast<int>(child_->pid()) : -1; }

std::string ExternalSegmenter::lastStderrLine() const { return child_ ? child_->lastStderrLine() : ""; }

std::string ExternalSegmenter::commandText() const {
  std::string s;
  for (const auto& a : params_.command) s += (s.empty() ? "" : " ") + a;
  if (s.size() > 160) s = s.substr(0, 157) + "...";
  return s;
}

void ExternalSegmenter::fail(const std::string& what) {
  std::string msg = "external segmenter '" + commandText() + "': " + what;
  if (child_) {
    child_->pumpStderr();
    child_->terminate();  // also reaps it, so the stderr it wrote while dying is read below
    child_->pumpStderr();
    if (!child_->lastStderrLine().empty()) msg += " (last stderr line: '" + child_->lastStderrLine() + "')";
  }
  failure_.emplace(msg);
  throw *failure_;
}

void ExternalSegmenter::send(std::uint16_t type, const std::uint8_t* payload, std::size_t n,
                             const std::string& what, Clock::time_point deadline, double timeout_s) {
  std::uint8_t h[protocol::kHeaderBytes];
  protocol::encodeHeader({protocol::kVersion, type, static_cast<std::uint32_t>(n)}, h);
  auto st = child_->writeAll(h, sizeof h, deadline);
  if (st == ChildProcess::IoStatus::kOk && n > 0) st = child_->writeAll(payload, n, deadline);
  if (st == ChildProcess::IoStatus::kTimeout)
    fail("timed out after " + secondsText(timeout_s) + " writing " + what +
         " (the child does not read its stdin)");
  if (st == ChildProcess::IoStatus::kClosed) {
    child_->waitExit(after(0.2));
    fail("closed its stdin (" + child_->describeExit() + ") while the harness wrote " + what);
  }
}

std::uint16_t ExternalSegmenter::receive(const std::string& what, Clock::time_point deadline,
                                         double timeout_s, std::uint32_t max_length) {
  std::uint8_t h[protocol::kHeaderBytes];
  auto onStatus = [&](ChildProcess::IoStatus st) {
    if (st == ChildProcess::IoStatus::kTimeout)
      fail("timed out after " + secondsText(timeout_s) + " waiting for " + what);
    if (st == ChildProcess::IoStatus::kClosed) {
      child_->waitExit(after(0.2));
      fail("closed its stdout (" + child_->describeExit() + ") while the harness waited for " + what);
    }
  };
  onStatus(child_->readExact(h, sizeof h, deadline));
  protocol::MessageHeader header;
  try {
    header = protocol::decodeHeader(h);
  } catch (const protocol::ProtocolError& e) {
    fail("sent a malformed message instead of " + what + ": " + e.what());
  }
  const bool text = header.type == static_cast<std::uint16_t>(MessageType::kError) ||
                    header.type == static_cast<std::uint16_t>(MessageType::kReady);
  const std::uint32_t limit = text ? protocol::kMaxTextBytes : max_length;
  if (header.length > limit)
    fail("sent a malformed message instead of " + what + ": " + protocol::messageTypeName(header.type) +
         " of " + std::to_string(header.length) + " bytes, expected at most " + std::to_string(limit));
  // Grown as the bytes arrive: a child that announces 256 MiB and stalls costs what it sent.
  payload_.clear();
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  while (payload_.size() < header.length) {
    const std::size_t at = payload_.size();
    payload_.resize(at + std::min<std::size_t>(kChunk, header.length - at));
    onStatus(child_->readExact(payload_.data() + at, payload_.size() - at, deadline));
  }
  if (header.type == static_cast<std::uint16_t>(MessageType::kError)) {
    std::string message(payload_.begin(), payload_.end());
    for (char& c : message)
      if (c == '\n' || c == '\r') c = ' ';
    fail("sent ERROR instead of " + what + ": " + message);
  }
  return header.type;
}

void ExternalSegmenter::start(std::uint32_t width, std::uint32_t height) {
  const auto t0 = Clock::now();
  ChildProcessOptions options;
  options.argv = params_.command;
  options.working_dir = params_.working_dir;
  options.on_stderr_line = on_stderr_line_;
  try {
    child_ = std::make_unique<ChildProcess>(std::move(options));
  } catch (const ChildProcessError& e) {
    fail(std::string("could not be started: ") + e.what());
  }
  protocol::Hello hello;
  hello.width = width;
  hello.height = height;
  hello.depth = params_.send_depth;
  hello.seed = params_.seed;
  if (camera_info_) {
    hello.fx = camera_info_->fx();
    hello.fy = camera_info_->fy();
    hello.cx = camera_info_->cx();
    hello.cy = camera_info_->cy();
  }
  const std::string json = protocol::encodeHello(hello);
  const auto deadline = after(params_.startup_timeout);
  send(static_cast<std::uint16_t>(MessageType::kHello), reinterpret_cast<const std::uint8_t*>(json.data()),
       json.size(), "HELLO", deadline, params_.startup_timeout);
  const std::uint16_t type = receive("READY", deadline, params_.startup_timeout, protocol::kMaxTextBytes);
  if (type != static_cast<std::uint16_t>(MessageType::kReady))
    fail("sent " + protocol::messageTypeName(type) + ", expected READY");
  try {
    const protocol::Ready ready = protocol::decodeReady(std::string(payload_.begin(), payload_.end()));
    child_name_ = ready.name;
    reply_form_ = ready.reply;
    for (const auto& [model_class, harness_class] : ready.classes)
      child_classes_ += (child_classes_.empty() ? "" : ", ") + model_class + "=" + harness_class;
  } catch (const protocol::ProtocolError& e) {
    fail(std::string("sent a malformed READY: ") + e.what());
  }
  width_ = width;
  height_ = height;
  stats_.startup_s = std::chrono::duration<double>(Clock::now() - t0).count();
}

Segmentation ExternalSegmenter::segment(const SegmenterInput& input) {
  checkSegmenterInput(input, "external segmenter");
  if (failure_) throw *failure_;
  const msgs::Image& rgb = *input.rgb;
  if (!child_) start(rgb.width, rgb.height);
  if (rgb.width != width_ || rgb.height != height_)
    throw UserError("external segmenter: expected every image at the handshake's size " +
                    std::to_string(width_) + "x" + std::to_string(height_) + ", got " +
                    std::to_string(rgb.width) + "x" + std::to_string(rgb.height));
  const msgs::Image* depth = params_.send_depth ? input.depth : nullptr;
  if (depth != nullptr && depth->encoding != msgs::encodings::k16UC1 &&
      depth->encoding != msgs::encodings::k32FC1)
    throw UserError("external segmenter: depth: expected 16UC1 [mm] or 32FC1 [m], got " + depth->encoding);

  const auto t0 = Clock::now();
  const auto deadline = after(params_.timeout);  // one budget for writing the FRAME and reading its RESULT
  child_->pumpStderr();
  const std::uint64_t seq = next_seq_++;
  protocol::encodeFrame(seq, rgb, depth, frame_);
  const std::string what = "RESULT of frame " + std::to_string(seq);
  send(static_cast<std::uint16_t>(MessageType::kFrame), frame_.data(), frame_.size(),
       "FRAME " + std::to_string(seq), deadline, params_.timeout);
  const std::uint16_t type = receive(what, deadline, params_.timeout, protocol::kMaxPayloadBytes);
  if (type != static_cast<std::uint16_t>(MessageType::kResultClasses) &&
      type != static_cast<std::uint16_t>(MessageType::kResultInstances))
    fail("sent " + protocol::messageTypeName(type) + ", expected " + what);
  protocol::Result result;
  try {
    result = protocol::decodeResult(static_cast<MessageType>(type), payload_);
  } catch (const protocol::ProtocolError& e) {
    fail("sent a malformed " + what + ": " + e.what());
  }
  if (result.seq != seq)
    fail("sent the RESULT of frame " + std::to_string(result.seq) + ", expected frame " +
         std::to_string(seq));
  if (result.width != rgb.width || result.height != rgb.height)
    fail("sent a " + std::to_string(result.width) + "x" + std::to_string(result.height) + " " + what +
         ", expected " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height));

  const auto t_received = Clock::now();
  Segmentation seg;
  seg.header = rgb.header;
  if (type == static_cast<std::uint16_t>(MessageType::kResultClasses)) {
    // No scores in a class image: instancesFromClassImage gives each component confidence 1.
    seg.instances = instancesFromClassImage(
        result.classes, {msgs::SegClass::kTraversable, msgs::SegClass::kObstacle}, params_.min_instance_area);
    seg.classes = std::move(result.classes);
  } else {
    seg.instances = std::move(result.instances);
    seg.classes = composeClassImage(rgb.width, rgb.height, seg.instances);
  }
  seg.classes.header = rgb.header;
  seg.latency = msgs::Duration::fromSeconds(params_.latency);

  const auto t1 = Clock::now();
  const double dt = std::chrono::duration<double>(t1 - t0).count();
  stats_.convert_s += std::chrono::duration<double>(t1 - t_received).count();
  ++stats_.frames;
  stats_.total_s += dt;
  stats_.max_s = std::max(stats_.max_s, dt);
  return seg;
}

}  // namespace ob::perception
