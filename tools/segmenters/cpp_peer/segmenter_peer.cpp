// segmenter_peer: the external segmenter protocol (docs/segmenter-protocol.md) in plain C++17
// and POSIX, with no code of the harness: what a user's non-Python segmenter has to do. Its
// segmentation is a fixed rule the tests can predict, and it misbehaves on request:
//
//   segmenter_peer [--mode MODE] [--frames N] [--name NAME]
//
//   ok-classes     class image: pixel class = red % 3; background where depth is sent and NaN
//   null           class image, all background, without looking at the frame (the protocol's
//                  own cost, for the benchmark)
//   ok-instances   the same as instance masks: one traversable (score 0.75) and one obstacle
//                  (score 0.5) instance, ROI the tight box of their pixels
//   exit-after     answers N frames, then writes a line to stderr and exits with status 3
//   crash          answers N frames, then abort()s (killed by signal 6)
//   hang-hello     never answers HELLO
//   hang           answers READY, never answers a FRAME
//   no-read        answers READY, then never reads stdin again (the harness's write must time out)
//   garbage        answers a FRAME with text instead of a message
//   wrong-size     answers a class image of half the size
//   wrong-seq      answers with the frame's sequence number + 1
//   bad-class      answers a class image holding the value 7
//   error-message  answers a FRAME with ERROR "model exploded: out of memory"
//   stderr-spam    writes 2000 lines (~200 kB) to stderr per frame, then answers as ok-classes
//   ignore-term    as ok-classes, but ignores SIGTERM and never exits on EOF or BYE
//
// Little-endian host assumed (x86-64, aarch64), as the protocol is little-endian.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr std::uint16_t kVersion = 1;
enum : std::uint16_t {
  kHello = 1,
  kReady = 2,
  kFrame = 3,
  kClasses = 4,
  kInstances = 5,
  kError = 6,
  kBye = 7
};

bool readExact(void* p, std::size_t n) {
  auto* c = static_cast<char*>(p);
  while (n > 0) {
    const ssize_t r = ::read(0, c, n);
    if (r <= 0) return false;
    c += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

void writeAll(const void* p, std::size_t n) {
  const auto* c = static_cast<const char*>(p);
  while (n > 0) {
    const ssize_t w = ::write(1, c, n);
    if (w <= 0) std::exit(4);
    c += w;
    n -= static_cast<std::size_t>(w);
  }
}

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &v, sizeof(T));
}
template <class T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

void sendMessage(std::uint16_t type, const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> h = {'O', 'B', 'S', 'G'};
  put<std::uint16_t>(h, kVersion);
  put<std::uint16_t>(h, type);
  put<std::uint32_t>(h, static_cast<std::uint32_t>(payload.size()));
  writeAll(h.data(), h.size());
  writeAll(payload.data(), payload.size());
}

//! One message from stdin; false on EOF. Exits 5 on a bad header.
bool receive(std::uint16_t& type, std::vector<std::uint8_t>& payload) {
  std::uint8_t h[12];
  if (!readExact(h, sizeof h)) return false;
  if (std::memcmp(h, "OBSG", 4) != 0 || get<std::uint16_t>(h + 4) != kVersion) {
    std::fprintf(stderr, "segmenter_peer: bad header\n");
    std::exit(5);
  }
  type = get<std::uint16_t>(h + 6);
  payload.resize(get<std::uint32_t>(h + 8));
  return payload.empty() || readExact(payload.data(), payload.size());
}

//! The number after "key": in a flat JSON object, or `fallback`.
double jsonNumber(const std::string& json, const std::string& key, double fallback) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return fallback;
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

void sleepForever() {
  for (;;) ::pause();
}

}  // namespace

int main(int argc, char** argv) {
  std::string mode = "ok-classes", name = "cpp-peer";
  long frames_before_exit = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mode" && i + 1 < argc) {
      mode = argv[++i];
    } else if (a == "--frames" && i + 1 < argc) {
      frames_before_exit = std::strtol(argv[++i], nullptr, 10);
    } else if (a == "--name" && i + 1 < argc) {
      name = argv[++i];
    } else {
      std::fprintf(stderr, "segmenter_peer: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (mode == "ignore-term") std::signal(SIGTERM, SIG_IGN);
  std::fprintf(stderr, "segmenter_peer: mode %s\n", mode.c_str());

  std::uint16_t type = 0;
  std::vector<std::uint8_t> payload;
  if (!receive(type, payload) || type != kHello) {
    std::fprintf(stderr, "segmenter_peer: expected HELLO\n");
    return 5;
  }
  if (mode == "hang-hello") sleepForever();
  const std::string hello(payload.begin(), payload.end());
  // The name says what HELLO said, so a test can check the handshake.
  char ready[512];
  std::snprintf(
      ready, sizeof ready,
      "{\"protocol\": 1, \"name\": \"%s %gx%g depth=%s fx=%g seed=%.0f\", \"reply\": \"%s\", "
      "\"classes\": {\"class0\": \"obstacle\", \"class1\": \"traversable\", \"class2\": \"background\"}}",
      name.c_str(), jsonNumber(hello, "width", 0), jsonNumber(hello, "height", 0),
      hello.find("\"depth\":true") != std::string::npos ? "yes" : "no", jsonNumber(hello, "fx", 0),
      jsonNumber(hello, "seed", 0), mode == "ok-instances" ? "instances" : "classes");
  sendMessage(kReady, std::vector<std::uint8_t>(ready, ready + std::strlen(ready)));
  if (mode == "no-read") sleepForever();

  long answered = 0;
  std::vector<std::uint8_t> cls, out;  // kept across frames: no fresh pages to fault in each time
  while (receive(type, payload)) {
    if (type == kBye) break;
    if (type != kFrame || payload.size() < 32) {
      std::fprintf(stderr, "segmenter_peer: expected FRAME\n");
      return 5;
    }
    const auto seq = get<std::uint64_t>(payload.data());
    const auto w = get<std::uint32_t>(payload.data() + 16), h = get<std::uint32_t>(payload.data() + 20);
    const auto rgb_len = get<std::uint32_t>(payload.data() + 24),
               depth_len = get<std::uint32_t>(payload.data() + 28);
    const std::size_t n = std::size_t{w} * h;
    if (rgb_len != n * 3 || (depth_len != 0 && depth_len != n * 4) ||
        payload.size() != 32 + rgb_len + depth_len) {
      std::fprintf(stderr, "segmenter_peer: FRAME %llu: inconsistent lengths\n",
                   static_cast<unsigned long long>(seq));
      return 5;
    }
    if ((mode == "exit-after" || mode == "crash") && answered >= frames_before_exit) {
      std::fprintf(stderr, "segmenter_peer: giving up after %ld frames\n", answered);
      if (mode == "crash") std::abort();
      return 3;
    }
    if (mode == "hang") sleepForever();
    if (mode == "garbage") {
      const char text[] = "Traceback (most recent call last): not a protocol message\n";
      writeAll(text, sizeof text - 1);
      continue;
    }
    if (mode == "error-message") {
      const std::string e = "model exploded: out of memory";
      sendMessage(kError, std::vector<std::uint8_t>(e.begin(), e.end()));
      continue;
    }
    if (mode == "stderr-spam")
      for (int i = 0; i < 2000; ++i)
        std::fprintf(stderr,
                     "segmenter_peer: frame %llu spam line %d ......................................\n",
                     static_cast<unsigned long long>(seq), i);

    const std::uint8_t* rgb = payload.data() + 32;
    const std::uint8_t* depth = depth_len ? rgb + rgb_len : nullptr;
    cls.assign(n, 2);
    if (mode != "null") {
      for (std::size_t i = 0; i < n; ++i) {
        cls[i] = static_cast<std::uint8_t>(rgb[3 * i] % 3);
        if (depth != nullptr && std::isnan(get<float>(depth + 4 * i))) cls[i] = 2;
      }
    }
    if (mode == "bad-class") cls[n / 2] = 7;
    out.clear();
    put<std::uint64_t>(out, mode == "wrong-seq" ? seq + 1 : seq);
    if (mode == "ok-instances") {
      put<std::uint32_t>(out, w);
      put<std::uint32_t>(out, h);
      put<std::uint32_t>(out, 2);
      for (std::uint8_t c : {std::uint8_t{1}, std::uint8_t{0}}) {
        std::uint32_t x1 = w, y1 = h, x2 = 0, y2 = 0;
        for (std::uint32_t v = 0; v < h; ++v)
          for (std::uint32_t u = 0; u < w; ++u)
            if (cls[v * w + u] == c) {
              x1 = std::min(x1, u), y1 = std::min(y1, v), x2 = std::max(x2, u + 1), y2 = std::max(y2, v + 1);
            }
        if (x2 == 0) x1 = y1 = 0;
        put<std::uint8_t>(out, c);
        for (int i = 0; i < 3; ++i) put<std::uint8_t>(out, 0);
        put<std::int32_t>(out, c);  // the model's own class id
        put<float>(out, c == 1 ? 0.75F : 0.5F);
        put<std::int32_t>(out, static_cast<std::int32_t>(x1));
        put<std::int32_t>(out, static_cast<std::int32_t>(y1));
        put<std::uint32_t>(out, x2 - x1);
        put<std::uint32_t>(out, y2 - y1);
        for (std::uint32_t v = y1; v < y2; ++v)
          for (std::uint32_t u = x1; u < x2; ++u) put<std::uint8_t>(out, cls[v * w + u] == c ? 255 : 0);
      }
      sendMessage(kInstances, out);
    } else {
      const std::uint32_t rw = mode == "wrong-size" ? w / 2 : w, rh = mode == "wrong-size" ? h / 2 : h;
      put<std::uint32_t>(out, rw);
      put<std::uint32_t>(out, rh);
      out.insert(out.end(), cls.begin(), cls.begin() + static_cast<std::ptrdiff_t>(std::size_t{rw} * rh));
      sendMessage(kClasses, out);
    }
    ++answered;
  }
  if (mode == "ignore-term") sleepForever();
  return 0;
}
