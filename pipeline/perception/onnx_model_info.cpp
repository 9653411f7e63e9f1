#include "pipeline/perception/onnx_model_info.hpp"

#include <cctype>
#include <set>
#include <stdexcept>

#include "common/error.hpp"

namespace ob::perception {
namespace {

// Field numbers of onnx.proto.
namespace model_proto {
constexpr int kIrVersion = 1, kProducerName = 2, kGraph = 7, kOpsetImport = 8, kMetadataProps = 14;
}
namespace graph_proto {
constexpr int kInitializer = 5, kInput = 11, kOutput = 12;
}
constexpr int kTensorProtoName = 8;
constexpr int kValueInfoName = 1, kValueInfoType = 2;
constexpr int kTypeTensor = 1, kTensorShape = 2, kShapeDim = 1, kDimValue = 1, kDimParam = 2;
constexpr int kOpsetDomain = 1, kOpsetVersion = 2;
constexpr int kEntryKey = 1, kEntryValue = 2;

struct Malformed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

//! A protobuf message's bytes, read field by field.
class Reader {
 public:
  Reader(const char* begin, const char* end) : p_(begin), end_(end) {}
  bool done() const { return p_ >= end_; }

  struct Field {
    int number = 0;
    int wire_type = 0;
    std::uint64_t varint = 0;    // wire type 0
    const char* data = nullptr;  // wire type 2
    std::size_t size = 0;        // wire type 2
    Reader sub() const { return Reader(data, data + size); }
    std::string str() const { return std::string(data, size); }
  };

  Field next() {
    Field f;
    const std::uint64_t key = varint();
    f.number = static_cast<int>(key >> 3);
    f.wire_type = static_cast<int>(key & 7);
    switch (f.wire_type) {
      case 0:
        f.varint = varint();
        break;
      case 1:
        skip(8);
        break;
      case 2: {
        const std::uint64_t n = varint();
        if (n > static_cast<std::uint64_t>(end_ - p_)) throw Malformed("a field runs past the end");
        f.data = p_;
        f.size = static_cast<std::size_t>(n);
        p_ += n;
        break;
      }
      case 5:
        skip(4);
        break;
      default:
        throw Malformed("unknown wire type " + std::to_string(f.wire_type));
    }
    return f;
  }

 private:
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (p_ >= end_) throw Malformed("truncated varint");
      const auto b = static_cast<unsigned char>(*p_++);
      v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
      if ((b & 0x80) == 0) return v;
    }
    throw Malformed("varint too long");
  }
  void skip(std::size_t n) {
    if (n > static_cast<std::size_t>(end_ - p_)) throw Malformed("a field runs past the end");
    p_ += n;
  }
  const char* p_;
  const char* end_;
};

struct ValueInfo {
  std::string name;
  std::vector<std::int64_t> shape;
};

ValueInfo readValueInfo(Reader r) {
  ValueInfo v;
  while (!r.done()) {
    const auto f = r.next();
    if (f.number == kValueInfoName && f.wire_type == 2) v.name = f.str();
    if (f.number != kValueInfoType || f.wire_type != 2) continue;
    for (Reader type = f.sub(); !type.done();) {
      const auto t = type.next();
      if (t.number != kTypeTensor || t.wire_type != 2) continue;
      for (Reader tensor = t.sub(); !tensor.done();) {
        const auto s = tensor.next();
        if (s.number != kTensorShape || s.wire_type != 2) continue;
        for (Reader shape = s.sub(); !shape.done();) {
          const auto d = shape.next();
          if (d.number != kShapeDim || d.wire_type != 2) continue;
          std::int64_t value = -1;
          for (Reader dim = d.sub(); !dim.done();) {
            const auto x = dim.next();
            if (x.number == kDimValue && x.wire_type == 0) value = static_cast<std::int64_t>(x.varint);
            if (x.number == kDimParam) value = -1;
          }
          v.shape.push_back(value);
        }
      }
    }
  }
  return v;
}

}  // namespace

OnnxModelInfo readOnnxModelInfo(const std::string& bytes, const std::string& file) {
  OnnxModelInfo info;
  try {
    std::vector<ValueInfo> inputs;
    std::set<std::string> initializers;
    bool has_graph = false;
    for (Reader model(bytes.data(), bytes.data() + bytes.size()); !model.done();) {
      const auto f = model.next();
      if (f.number == model_proto::kIrVersion && f.wire_type == 0)
        info.ir_version = static_cast<std::int64_t>(f.varint);
      if (f.wire_type != 2) continue;
      if (f.number == model_proto::kProducerName) info.producer = f.str();
      if (f.number == model_proto::kOpsetImport) {
        std::string domain;
        std::int64_t version = 0;
        for (Reader r = f.sub(); !r.done();) {
          const auto o = r.next();
          if (o.number == kOpsetDomain && o.wire_type == 2) domain = o.str();
          if (o.number == kOpsetVersion && o.wire_type == 0) version = static_cast<std::int64_t>(o.varint);
        }
        if (domain.empty() || domain == "ai.onnx") info.opset = version;
      }
      if (f.number == model_proto::kMetadataProps) {
        std::string key, value;
        for (Reader r = f.sub(); !r.done();) {
          const auto e = r.next();
          if (e.number == kEntryKey && e.wire_type == 2) key = e.str();
          if (e.number == kEntryValue && e.wire_type == 2) value = e.str();
        }
        info.metadata[key] = value;
      }
      if (f.number == model_proto::kGraph) {
        has_graph = true;
        for (Reader g = f.sub(); !g.done();) {
          const auto n = g.next();
          if (n.wire_type != 2) continue;
          if (n.number == graph_proto::kInput) inputs.push_back(readValueInfo(n.sub()));
          if (n.number == graph_proto::kOutput) info.output_names.push_back(readValueInfo(n.sub()).name);
          if (n.number == graph_proto::kInitializer) {
            for (Reader t = n.sub(); !t.done();) {
              const auto x = t.next();
              if (x.number == kTensorProtoName && x.wire_type == 2) initializers.insert(x.str());
            }
          }
        }
      }
    }
    if (!has_graph || info.ir_version <= 0) throw Malformed("no graph or IR version");
    // Old exporters list the weights among the inputs too: the image is the first real input.
    for (const auto& in : inputs) {
      if (initializers.count(in.name)) continue;
      info.input_name = in.name;
      info.input_shape = in.shape;
      break;
    }
  } catch (const Malformed& e) {
    throw UserError(file + ": expected an ONNX model file, cannot parse it (" + e.what() + ")");
  }
  return info;
}

std::map<int, std::string> parseUltralyticsNames(const std::string& names) {
  // "{0: 'obstacle', 1: 'traversable'}"
  std::map<int, std::string> out;
  std::size_t i = 0;
  auto skipSpace = [&] {
    while (i < names.size() && std::isspace(static_cast<unsigned char>(names[i]))) ++i;
  };
  skipSpace();
  if (i >= names.size() || names[i] != '{') return {};
  ++i;
  for (;;) {
    skipSpace();
    if (i < names.size() && names[i] == '}') return out;
    std::size_t digits = i;
    while (digits < names.size() && std::isdigit(static_cast<unsigned char>(names[digits]))) ++digits;
    if (digits == i) return {};
    const int id = std::stoi(names.substr(i, digits - i));
    i = digits;
    skipSpace();
    if (i >= names.size() || names[i] != ':') return {};
    ++i;
    skipSpace();
    if (i >= names.size() || (names[i] != '\'' && names[i] != '"')) return {};
    const char quote = names[i++];
    const std::size_t close = names.find(quote, i);
    if (close == std::string::npos) return {};
    out[id] = names.substr(i, close - i);
    i = close + 1;
    skipSpace();
    if (i < names.size() && names[i] == ',') ++i;
  }
}

}  // namespace ob::perception
