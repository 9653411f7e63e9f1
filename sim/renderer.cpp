#include "sim/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "common/random.hpp"

namespace ob::sim {

namespace {

// One vertex as the GPU sees it; the same positions as the scene's (and Bullet's) meshes.
struct GlVertex {
  float pos[3];
  float normal[3];
  std::uint8_t colour[4];
  std::uint32_t id;  // object id << 8 | label
};
static_assert(sizeof(GlVertex) == 32, "tightly packed vertex");

constexpr double kChunkSize = 3.0;       // [m] side of the ground tiles the geometry is binned into
constexpr int kNoiseSize = 256;          // [texels] side of the ground's noise texture
constexpr float kLightmapTexel = 0.03F;  // [m] ground light map resolution (capped at 4096 texels)

// Objects (everything but the ground): lit per vertex — the sun's shadow map is sampled in the
// vertex shader — so the fragment shader only writes the three targets. On llvmpipe a texture
// sample per fragment costs about as much as the whole rest of the frame.
const char* kObjectVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
layout(location = 3) in uint a_id;
uniform mat4 u_view_proj;
uniform mat4 u_view;
uniform mat4 u_light_view_proj;
uniform vec3 u_camera_pos;
uniform vec3 u_sun_dir;
uniform float u_sun_intensity;
uniform float u_shadow_bias;
uniform sampler2DShadow u_shadow;
out vec3 v_colour;
out float v_depth;
flat out uint v_id;
void main() {
  vec4 w = vec4(a_pos, 1.0);
  gl_Position = u_view_proj * w;
  v_depth = -(u_view * w).z;
  v_id = a_id;
  vec3 n = faceforward(a_normal, a_pos - u_camera_pos, a_normal);  // blades are two-sided
  vec4 l = u_light_view_proj * w;
  vec3 p = l.xyz / l.w * 0.5 + 0.5;
  float lit = 1.0;
  if (all(greaterThan(p, vec3(0.0))) && all(lessThan(p, vec3(1.0))))
    lit = texture(u_shadow, vec3(p.xy, p.z - u_shadow_bias));
  float light = 0.30 + 0.12 * n.z + 0.75 * u_sun_intensity * max(dot(n, u_sun_dir), 0.0) * lit;
  v_colour = a_colour.rgb * light;
}
)";

const char* kObjectFs = R"(#version 330 core
in vec3 v_colour;
in float v_depth;
flat in uint v_id;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_id;
void main() {
  o_colour = vec4(clamp(v_colour, 0.0, 1.0), 1.0);
  o_depth = v_depth;
  o_id = v_id;
}
)";

// The ground: one sample of a light map baked at start-up (soil/dry-grass noise × sun and
// shadows, the scene is static), so its shadows keep the shadow map's resolution.
const char* kGroundVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 3) in uint a_id;
uniform mat4 u_view_proj;
uniform mat4 u_view;
uniform vec2 u_ground_min;
uniform vec2 u_ground_size;
out vec2 v_uv;
out float v_depth;
flat out uint v_id;
void main() {
  vec4 w = vec4(a_pos, 1.0);
  gl_Position = u_view_proj * w;
  v_depth = -(u_view * w).z;
  v_id = a_id;
  v_uv = (a_pos.xy - u_ground_min) / u_ground_size;
}
)";

const char* kGroundFs = R"(#version 330 core
in vec2 v_uv;
in float v_depth;
flat in uint v_id;
uniform sampler2D u_lightmap;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_id;
void main() {
  o_colour = texture(u_lightmap, v_uv);
  o_depth = v_depth;
  o_id = v_id;
}
)";

// Light map bake: the ground seen from above, orthographically, one texel per few centimetres.
// A plane is lit with its one normal (u_ground_normal); a rough ground (ROUGH_GROUND defined,
// see bakeSource()) with its vertices' smooth normals, so the bumps show as light and shade.
const char* kBakeVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
#ifdef ROUGH_GROUND
layout(location = 1) in vec3 a_normal;
out vec3 v_normal;
#endif
uniform vec2 u_ground_min;
uniform vec2 u_ground_size;
uniform mat4 u_light_view_proj;
out vec3 v_world;
out vec4 v_light;
void main() {
  gl_Position = vec4((a_pos.xy - u_ground_min) / u_ground_size * 2.0 - 1.0, 0.0, 1.0);
  v_world = a_pos;
  v_light = u_light_view_proj * vec4(a_pos, 1.0);
#ifdef ROUGH_GROUND
  v_normal = a_normal;
#endif
}
)";

const char* kBakeFs = R"(#version 330 core
in vec3 v_world;
in vec4 v_light;
#ifdef ROUGH_GROUND
in vec3 v_normal;
#endif
uniform sampler2DShadow u_shadow;
uniform sampler2D u_noise;  // smooth, tiling value noise in [0, 1]
uniform float u_shadow_bias;
uniform vec3 u_ground_lo;
uniform vec3 u_ground_hi;
uniform vec3 u_ground_normal;
uniform vec3 u_sun_dir;
uniform float u_sun_intensity;
out vec4 o_colour;
void main() {
  float n = 0.6 * texture(u_noise, v_world.xy * 0.05).r + 0.4 * texture(u_noise, v_world.xy * 0.23).r;
  float grain = texture(u_noise, v_world.xy * 1.7).r;
  vec3 base = mix(u_ground_lo, u_ground_hi, smoothstep(0.3, 0.7, n)) * (0.8 + 0.4 * grain);
  vec3 p = v_light.xyz / v_light.w * 0.5 + 0.5;
  float lit = 1.0;
  if (all(greaterThan(p, vec3(0.0))) && all(lessThan(p, vec3(1.0))))
    lit = texture(u_shadow, vec3(p.xy, p.z - u_shadow_bias));
#ifdef ROUGH_GROUND
  vec3 normal = normalize(v_normal);
#else
  vec3 normal = u_ground_normal;
#endif
  float light = 0.30 + 0.12 * normal.z + 0.75 * u_sun_intensity * max(dot(normal, u_sun_dir), 0.0) * lit;
  o_colour = vec4(clamp(base * light, 0.0, 1.0), 1.0);
}
)";

const char* kShadowVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * vec4(a_pos, 1.0); }
)";

const char* kShadowFs = R"(#version 330 core
void main() {}
)";

GLuint compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: shader compile failed: ") + log);
  }
  return s;
}

//! A bake shader's source, with ROUGH_GROUND defined after its #version line for a rough ground.
std::string bakeSource(const char* source, bool rough) {
  std::string s(source);
  if (rough) s.insert(s.find('\n') + 1, "#define ROUGH_GROUND\n");
  return s;
}

GLuint link(const char* vs, const char* fs) {
  GLuint p = glCreateProgram();
  GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: program link failed: ") + log);
  }
  return p;
}

void checkGl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR)
    throw std::runtime_error(std::string("renderer: GL error ") + std::to_string(e) + " in " + where);
}

Eigen::Matrix4f lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up_hint) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up_hint).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

//! How a chunk is drawn: the ground with its light map; closed meshes with back faces culled;
//! blades two-sided.
enum class Pass : int { kGround = 0, kClosed = 1, kTwoSided = 2 };

struct Chunk {
  GLsizei first = 0;  // index into the index buffer
  GLsizei count = 0;
  Pass pass = Pass::kClosed;
  Eigen::Vector3f min, max;
};

//! Tiling smooth value noise in [0, 255]: two octaves of a random lattice, smoothstep-interpolated.
std::vector<std::uint8_t> smoothNoise(Rng& rng) {
  std::vector<double> acc(kNoiseSize * kNoiseSize, 0.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const auto& [cells, weight] : {std::pair<int, double>{8, 0.65}, {32, 0.35}}) {
    std::vector<double> lattice(cells * cells);
    for (double& v : lattice) v = u(rng);
    const double step = static_cast<double>(kNoiseSize) / cells;
    for (int y = 0; y < kNoiseSize; ++y) {
      for (int x = 0; x < kNoiseSize; ++x) {
        const double fx = x / step, fy = y / step;
        const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
        double tx = fx - x0, ty = fy - y0;
        tx = tx * tx * (3 - 2 * tx);
        ty = ty * ty * (3 - 2 * ty);
        // `n`, not the binding: clang 14 cannot capture a structured binding (C++20 allows it).
        auto at = [&, n = cells](int i, int j) { return lattice[(j % n) * n + (i % n)]; };
        const double top = at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx;
        const double bottom = at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx;
        acc[y * kNoiseSize + x] += weight * (top * (1 - ty) + bottom * ty);
      }
    }
  }
  std::vector<std::uint8_t> out(acc.size());
  for (std::size_t i = 0; i < acc.size(); ++i) out[i] = static_cast<std::uint8_t>(std::lround(255 * acc[i]));
  return out;
}

GLuint makeTexture(GLenum internal, GLenum format, const std::vector<std::uint8_t>& data, GLint filter) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), kNoiseSize, kNoiseSize, 0, format,
               GL_UNSIGNED_BYTE, data.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

//! True when the box is entirely outside one of the frustum planes of `vp` (clip = vp · world).
bool outsideFrustum(const Eigen::Matrix4f& vp, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  // Planes (Gribb–Hartmann): row3 ± row0, row3 ± row1, row3 ± row2.
  for (int i = 0; i < 6; ++i) {
    const Eigen::RowVector4f plane = vp.row(3) + (i % 2 ? -1.0F : 1.0F) * vp.row(i / 2);
    const Eigen::Vector3f pv((plane(0) >= 0 ? hi : lo).x(), (plane(1) >= 0 ? hi : lo).y(),
                             (plane(2) >= 0 ? hi : lo).z());
    if (plane.head<3>().dot(pv) + plane(3) < 0) return true;
  }
  return false;
}

}  // namespace

struct Renderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> dummy = std::vector<std::uint8_t>(16 * 16 * 4);
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLuint object_prog = 0, ground_prog = 0, shadow_prog = 0;
  GLuint fbo = 0, rb_colour = 0, rb_depth_f = 0, rb_id = 0, rb_z = 0;
  GLuint shadow_fbo = 0, shadow_tex = 0, lightmap_tex = 0;
  std::vector<std::pair<float, std::size_t>> order;  // visible chunks by distance
  std::vector<Chunk> chunks;
  Eigen::Matrix4f light_vp = Eigen::Matrix4f::Identity();
  float shadow_bias = 0.0F;
  std::size_t last_triangles = 0;
  std::vector<std::uint8_t> rgba;
  std::vector<float> depth;
  std::vector<std::uint32_t> ids;

  void makeCurrent() {
    if (!OSMesaMakeCurrent(ctx, dummy.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
  }
  void buildGeometry(const Scene& scene, std::vector<GlVertex>& vertices,
                     std::vector<std::uint32_t>& indices);
  void uploadGeometry(const std::vector<GlVertex>& vertices, const std::vector<std::uint32_t>& indices);
  void createMainFramebuffer(int w, int h);
  void renderShadowMap(const Eigen::Vector3d& to_sun, int shadow_map_size, GLsizei index_count);
  void bakeGroundLightmap(const Scene& scene, const SunConfig& sun, const Eigen::Vector3d& to_sun,
                          GLuint bake_prog);
  void setStaticUniforms(const Scene& scene, const SunConfig& sun, const Eigen::Vector3d& to_sun);
};

// The constructor's steps, in the order it runs them (each leaves the context current).

//! Every object's triangles, binned into ground tiles (kChunkSize) per pass for frustum culling:
//! one vertex/index array with a Chunk per bin.
void Renderer::Impl::buildGeometry(const Scene& scene, std::vector<GlVertex>& vertices,
                                   std::vector<std::uint32_t>& indices) {
  Impl& g = *this;
  using Key = std::tuple<long, long, int>;  // tile x, tile y, Pass
  std::map<Key, std::pair<std::vector<GlVertex>, std::vector<std::uint32_t>>> bins;
  for (const SceneObject& o : scene.objects()) {
    const Mesh& m = o.mesh;
    const std::uint32_t id = (o.info.id << 8) | static_cast<std::uint32_t>(o.info.label);
    const Pass pass = o.info.kind == ObjectKind::kGround ? Pass::kGround
                      : (o.info.kind == ObjectKind::kGrass || o.info.kind == ObjectKind::kWeeds)
                          ? Pass::kTwoSided
                          : Pass::kClosed;
    std::vector<std::pair<Key, std::uint32_t>> tris;
    tris.reserve(m.triangleCount());
    for (std::uint32_t t = 0; t < m.triangleCount(); ++t) {
      const Eigen::Vector3f c = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
                                 m.positions[m.indices[3 * t + 2]]) /
                                3.0F;
      tris.push_back({Key{std::lround(std::floor(c.x() / kChunkSize)),
                          std::lround(std::floor(c.y() / kChunkSize)), static_cast<int>(pass)},
                      t});
    }
    std::stable_sort(tris.begin(), tris.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    // Vertices shared by triangles of one bin stay shared; stamp = the bin they were copied to.
    std::vector<Key> stamp(m.vertexCount(), {LONG_MIN, LONG_MIN, -1});
    std::vector<std::uint32_t> remap(m.vertexCount(), 0);
    for (const auto& [key, t] : tris) {
      auto& bin = bins[key];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = m.indices[3 * t + k];
        if (stamp[v] != key) {
          stamp[v] = key;
          remap[v] = static_cast<std::uint32_t>(bin.first.size());
          GlVertex gv{};
          for (int i = 0; i < 3; ++i) {
            gv.pos[i] = m.positions[v][i];
            gv.normal[i] = m.normals[v][i];
            gv.colour[i] = m.colours[v][i];
          }
          gv.colour[3] = 255;
          gv.id = id;
          bin.first.push_back(gv);
        }
        bin.second.push_back(remap[v]);
      }
    }
  }
  for (auto& [key, bin] : bins) {
    Chunk c;
    c.pass = static_cast<Pass>(std::get<2>(key));
    c.first = static_cast<GLsizei>(indices.size());
    c.count = static_cast<GLsizei>(bin.second.size());
    c.min = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    c.max = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (const GlVertex& v : bin.first) {
      const Eigen::Vector3f p(v.pos[0], v.pos[1], v.pos[2]);
      c.min = c.min.cwiseMin(p);
      c.max = c.max.cwiseMax(p);
      vertices.push_back(v);
    }
    for (std::uint32_t i : bin.second) indices.push_back(base + i);
    g.chunks.push_back(c);
  }
}

//! The vertex and index buffers and their attribute layout (GlVertex).
void Renderer::Impl::uploadGeometry(const std::vector<GlVertex>& vertices,
                                    const std::vector<std::uint32_t>& indices) {
  Impl& g = *this;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GlVertex)), vertices.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(GlVertex),
                        reinterpret_cast<void*>(offsetof(GlVertex, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(GlVertex),
                        reinterpret_cast<void*>(offsetof(GlVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(GlVertex),
                        reinterpret_cast<void*>(offsetof(GlVertex, colour)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, sizeof(GlVertex),
                         reinterpret_cast<void*>(offsetof(GlVertex, id)));
  checkGl("vertex buffers");
}

//! The main framebuffer of `w` × `h` px: colour (RGBA8), depth [m] (R32F), id (R32UI), z-buffer.
void Renderer::Impl::createMainFramebuffer(int w, int h) {
  Impl& g = *this;
  glGenFramebuffers(1, &g.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  auto attach = [&](GLuint& rb, GLenum format, GLenum attachment) {
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
  };
  attach(g.rb_colour, GL_RGBA8, GL_COLOR_ATTACHMENT0);
  attach(g.rb_depth_f, GL_R32F, GL_COLOR_ATTACHMENT1);
  attach(g.rb_id, GL_R32UI, GL_COLOR_ATTACHMENT2);
  attach(g.rb_z, GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
  const GLenum bufs[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, bufs);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: main framebuffer incomplete");
}

//! The shadow map: orthographic from the sun (direction `to_sun`) over the whole scene, rendered
//! once into a `shadow_map_size`² depth texture; sets light_vp and shadow_bias.
void Renderer::Impl::renderShadowMap(const Eigen::Vector3d& to_sun, int shadow_map_size,
                                     GLsizei index_count) {
  Impl& g = *this;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (const Chunk& c : g.chunks) {
    lo = lo.cwiseMin(c.min);
    hi = hi.cwiseMax(c.max);
  }
  const Eigen::Vector3d centre = ((lo + hi) / 2).cast<double>();
  const double radius = ((hi - lo) / 2).cast<double>().norm() + 1.0;
  const Eigen::Vector3d up =
      std::abs(to_sun.z()) > 0.99 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix4f light_view = lookAt(centre + to_sun * radius * 2, centre, up);
  Eigen::Vector3f llo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f lhi = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector4f corner((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                 (i & 4) ? hi.z() : lo.z(), 1.0F);
    const Eigen::Vector3f lc = (light_view * corner).head<3>();
    llo = llo.cwiseMin(lc);
    lhi = lhi.cwiseMax(lc);
  }
  Eigen::Matrix4f ortho = Eigen::Matrix4f::Identity();
  const float near = -lhi.z() - 0.5F, far = -llo.z() + 0.5F;
  ortho(0, 0) = 2.0F / (lhi.x() - llo.x());
  ortho(1, 1) = 2.0F / (lhi.y() - llo.y());
  ortho(2, 2) = -2.0F / (far - near);
  ortho(0, 3) = -(lhi.x() + llo.x()) / (lhi.x() - llo.x());
  ortho(1, 3) = -(lhi.y() + llo.y()) / (lhi.y() - llo.y());
  ortho(2, 3) = -(far + near) / (far - near);
  g.light_vp = ortho * light_view;
  g.shadow_bias = 0.02F / (far - near);  // 2 cm along the light direction

  const int s = shadow_map_size;
  glGenTextures(1, &g.shadow_tex);
  glBindTexture(GL_TEXTURE_2D, g.shadow_tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, s, s, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);  // 2×2 PCF with the compare mode
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &g.shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, g.shadow_tex, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: shadow framebuffer incomplete");
  glViewport(0, 0, s, s);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5F, 2.0F);
  glUseProgram(g.shadow_prog);
  glUniformMatrix4fv(glGetUniformLocation(g.shadow_prog, "u_light_view_proj"), 1, GL_FALSE,
                     g.light_vp.data());
  glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  checkGl("shadow pass");
}

//! The ground light map: the ground drawn top-down into a texture, a few cm per texel, lit by
//! the sun with the shadow map (the bake program is deleted after).
void Renderer::Impl::bakeGroundLightmap(const Scene& scene, const SunConfig& sun,
                                        const Eigen::Vector3d& to_sun, GLuint bake_prog) {
  Impl& g = *this;
  const Ground& gp = scene.ground();
  const float gx = static_cast<float>(gp.max.x - gp.min.x), gy = static_cast<float>(gp.max.y - gp.min.y);
  const int lw = std::clamp(static_cast<int>(std::ceil(gx / kLightmapTexel)), 16, 4096);
  const int lh = std::clamp(static_cast<int>(std::ceil(gy / kLightmapTexel)), 16, 4096);
  Rng tex_rng = makeRng(scene.seed(), "render.ground_texture");
  const GLuint noise_tex = makeTexture(GL_R8, GL_RED, smoothNoise(tex_rng), GL_LINEAR);
  glGenTextures(1, &g.lightmap_tex);
  glBindTexture(GL_TEXTURE_2D, g.lightmap_tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, lw, lh, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  GLuint bake_fbo = 0;
  glGenFramebuffers(1, &bake_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, bake_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.lightmap_tex, 0);
  const GLenum bake_buf = GL_COLOR_ATTACHMENT0;
  glDrawBuffers(1, &bake_buf);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: light map framebuffer incomplete");
  glViewport(0, 0, lw, lh);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(bake_prog);
  const GroundConfig& gc = scene.config().ground;
  const Eigen::Vector3f ground_lo =
      Eigen::Vector3f(gc.colour.min[0], gc.colour.min[1], gc.colour.min[2]) / 255.0F;
  const Eigen::Vector3f ground_hi =
      Eigen::Vector3f(gc.colour.max[0], gc.colour.max[1], gc.colour.max[2]) / 255.0F;
  const Eigen::Vector3f ground_normal = gp.planeNormal().cast<float>();
  const Eigen::Vector3f sun_dir = to_sun.cast<float>();
  glUniform2f(glGetUniformLocation(bake_prog, "u_ground_min"), static_cast<float>(gp.min.x),
              static_cast<float>(gp.min.y));
  glUniform2f(glGetUniformLocation(bake_prog, "u_ground_size"), gx, gy);
  glUniformMatrix4fv(glGetUniformLocation(bake_prog, "u_light_view_proj"), 1, GL_FALSE, g.light_vp.data());
  glUniform1i(glGetUniformLocation(bake_prog, "u_shadow"), 0);
  glUniform1i(glGetUniformLocation(bake_prog, "u_noise"), 1);
  glUniform1f(glGetUniformLocation(bake_prog, "u_shadow_bias"), g.shadow_bias);
  glUniform3fv(glGetUniformLocation(bake_prog, "u_ground_lo"), 1, ground_lo.data());
  glUniform3fv(glGetUniformLocation(bake_prog, "u_ground_hi"), 1, ground_hi.data());
  glUniform3fv(glGetUniformLocation(bake_prog, "u_ground_normal"), 1, ground_normal.data());
  glUniform3fv(glGetUniformLocation(bake_prog, "u_sun_dir"), 1, sun_dir.data());
  glUniform1f(glGetUniformLocation(bake_prog, "u_sun_intensity"), static_cast<float>(sun.intensity));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, g.shadow_tex);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, noise_tex);
  for (const Chunk& c : g.chunks) {
    if (c.pass != Pass::kGround) continue;
    glDrawElements(GL_TRIANGLES, c.count, GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(static_cast<std::uintptr_t>(c.first) * sizeof(std::uint32_t)));
  }
  glFinish();
  checkGl("light map bake");
  glDeleteFramebuffers(1, &bake_fbo);
  glDeleteTextures(1, &noise_tex);
  glDeleteProgram(bake_prog);
}

//! The uniforms of the object and ground programs that stay the same for every frame.
void Renderer::Impl::setStaticUniforms(const Scene& scene, const SunConfig& sun,
                                       const Eigen::Vector3d& to_sun) {
  Impl& g = *this;
  const Ground& gp = scene.ground();
  const float gx = static_cast<float>(gp.max.x - gp.min.x), gy = static_cast<float>(gp.max.y - gp.min.y);
  const Eigen::Vector3f sun_dir = to_sun.cast<float>();
  glUseProgram(g.object_prog);
  glUniform1i(glGetUniformLocation(g.object_prog, "u_shadow"), 0);
  glUniformMatrix4fv(glGetUniformLocation(g.object_prog, "u_light_view_proj"), 1, GL_FALSE,
                     g.light_vp.data());
  glUniform1f(glGetUniformLocation(g.object_prog, "u_shadow_bias"), g.shadow_bias);
  glUniform3fv(glGetUniformLocation(g.object_prog, "u_sun_dir"), 1, sun_dir.data());
  glUniform1f(glGetUniformLocation(g.object_prog, "u_sun_intensity"), static_cast<float>(sun.intensity));
  glUseProgram(g.ground_prog);
  glUniform1i(glGetUniformLocation(g.ground_prog, "u_lightmap"), 1);
  glUniform2f(glGetUniformLocation(g.ground_prog, "u_ground_min"), static_cast<float>(gp.min.x),
              static_cast<float>(gp.min.y));
  glUniform2f(glGetUniformLocation(g.ground_prog, "u_ground_size"), gx, gy);
  checkGl("uniforms");
}

Renderer::Renderer(const Scene& scene, const RenderSettings& settings)
    : impl_(std::make_unique<Impl>()), settings_(settings) {
  // llvmpipe reads LP_NUM_THREADS when its screen is created (first context of the process).
  setenv("LP_NUM_THREADS", std::to_string(settings.threads).c_str(), /*overwrite=*/0);
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw std::runtime_error("renderer: OSMesaCreateContextAttribs (GL 3.3 core) failed");
  impl_->makeCurrent();
  Impl& g = *impl_;

  std::vector<GlVertex> vertices;
  std::vector<std::uint32_t> indices;
  g.buildGeometry(scene, vertices, indices);
  g.uploadGeometry(vertices, indices);
  g.object_prog = link(kObjectVs, kObjectFs);
  g.ground_prog = link(kGroundVs, kGroundFs);
  g.shadow_prog = link(kShadowVs, kShadowFs);
  const bool rough = scene.ground().rough();
  const GLuint bake_prog = link(bakeSource(kBakeVs, rough).c_str(), bakeSource(kBakeFs, rough).c_str());

  g.createMainFramebuffer(settings.intrinsics.width, settings.intrinsics.height);
  const SunConfig& sun = settings.sun;
  const Eigen::Vector3d to_sun(std::cos(sun.elevation) * std::cos(sun.azimuth),
                               std::cos(sun.elevation) * std::sin(sun.azimuth), std::sin(sun.elevation));
  g.renderShadowMap(to_sun, settings.shadow_map_size, static_cast<GLsizei>(indices.size()));
  g.bakeGroundLightmap(scene, sun, to_sun, bake_prog);
  g.setStaticUniforms(scene, sun, to_sun);
}

Renderer::~Renderer() {
  if (!impl_->ctx) return;
  Impl& g = *impl_;
  if (OSMesaMakeCurrent(g.ctx, g.dummy.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    const GLuint textures[] = {g.shadow_tex, g.lightmap_tex};
    glDeleteTextures(2, textures);
    glDeleteFramebuffers(1, &g.shadow_fbo);
    const GLuint rbs[] = {g.rb_colour, g.rb_depth_f, g.rb_id, g.rb_z};
    glDeleteRenderbuffers(4, rbs);
    glDeleteFramebuffers(1, &g.fbo);
    glDeleteProgram(g.object_prog);
    glDeleteProgram(g.ground_prog);
    glDeleteProgram(g.shadow_prog);
    glDeleteBuffers(1, &g.vbo);
    glDeleteBuffers(1, &g.ibo);
    glDeleteVertexArrays(1, &g.vao);
  }
  OSMesaDestroyContext(g.ctx);
}

std::string Renderer::glInfo() const {
  impl_->makeCurrent();
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  return str(GL_VENDOR) + " | " + str(GL_RENDERER) + " | " + str(GL_VERSION);
}

std::size_t Renderer::lastTriangleCount() const { return impl_->last_triangles; }

void Renderer::render(const Eigen::Isometry3d& camera_in_world, RenderOutput& out) {
  Impl& g = *impl_;
  g.makeCurrent();
  const PinholeIntrinsics& k = settings_.intrinsics;
  const int w = k.width, h = k.height;

  // GL eye frame = optical frame with y and z flipped (GL looks along −z, y up).
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1;
  flip(2, 2) = -1;
  const Eigen::Matrix4d view = flip * camera_in_world.inverse().matrix();
  const double n = settings_.near_clip, f = settings_.far_clip;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = 2.0 * k.fx / w;
  proj(0, 2) = 1.0 - 2.0 * (k.cx + 0.5) / w;
  proj(1, 1) = 2.0 * k.fy / h;
  proj(1, 2) = 2.0 * (k.cy + 0.5) / h - 1.0;
  proj(2, 2) = -(f + n) / (f - n);
  proj(2, 3) = -2.0 * f * n / (f - n);
  proj(3, 2) = -1.0;
  // The view-projection is formed in double and rounded once.
  const Eigen::Matrix4f vp = (proj * view).cast<float>();
  const Eigen::Matrix4f viewf = view.cast<float>();
  const Eigen::Vector3f cam = camera_in_world.translation().cast<float>();

  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const float sky[4] = {0.62F, 0.76F, 0.90F, 1.0F};
  const float zero_f[4] = {0, 0, 0, 0};
  const GLuint zero_u[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, sky);
  glClearBufferfv(GL_COLOR, 1, zero_f);
  glClearBufferuiv(GL_COLOR, 2, zero_u);
  const float one = 1.0F;
  glClearBufferfv(GL_DEPTH, 0, &one);
  for (GLuint prog : {g.object_prog, g.ground_prog}) {
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_proj"), 1, GL_FALSE, vp.data());
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_view"), 1, GL_FALSE, viewf.data());
  }
  glUseProgram(g.object_prog);
  glUniform3fv(glGetUniformLocation(g.object_prog, "u_camera_pos"), 1, cam.data());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, g.shadow_tex);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, g.lightmap_tex);
  glBindVertexArray(g.vao);

  // Visible chunks front to back, so the depth test rejects hidden fragments before shading;
  // the ground last, as everything else stands on it.
  g.order.clear();
  for (std::size_t i = 0; i < g.chunks.size(); ++i) {
    const Chunk& c = g.chunks[i];
    if (outsideFrustum(vp, c.min, c.max)) continue;
    const float d = (0.5F * (c.min + c.max) - cam).squaredNorm();
    g.order.push_back({c.pass == Pass::kGround ? d + 1e12F : d, i});
  }
  std::sort(g.order.begin(), g.order.end());
  g.last_triangles = 0;
  glCullFace(GL_BACK);
  Pass current = Pass::kClosed;
  glEnable(GL_CULL_FACE);
  for (const auto& [dist, i] : g.order) {
    const Chunk& c = g.chunks[i];
    if (c.pass != current) {
      if (c.pass == Pass::kTwoSided) {
        glDisable(GL_CULL_FACE);
      } else {
        glEnable(GL_CULL_FACE);
      }
      if (c.pass == Pass::kGround) glUseProgram(g.ground_prog);
      current = c.pass;
    }
    glDrawElements(GL_TRIANGLES, c.count, GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(static_cast<std::uintptr_t>(c.first) * sizeof(std::uint32_t)));
    g.last_triangles += static_cast<std::size_t>(c.count) / 3;
  }
  glDisable(GL_CULL_FACE);

  const std::size_t px = static_cast<std::size_t>(w) * h;
  g.rgba.resize(px * 4);
  g.depth.resize(px);
  g.ids.resize(px);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, g.rgba.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, g.depth.data());
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, g.ids.data());
  checkGl("render");

  out.width = w;
  out.height = h;
  out.rgb.resize(px * 3);
  out.depth.resize(px);
  out.labels.resize(px);
  out.objects.resize(px);
  for (int v = 0; v < h; ++v) {
    const std::size_t src = static_cast<std::size_t>(h - 1 - v) * w, dst = static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const std::size_t s = src + u, d = dst + u;
      out.rgb[3 * d] = g.rgba[4 * s];
      out.rgb[3 * d + 1] = g.rgba[4 * s + 1];
      out.rgb[3 * d + 2] = g.rgba[4 * s + 2];
      out.depth[d] = g.depth[s];
      out.labels[d] = static_cast<std::uint8_t>(g.ids[s] & 0xFFu);
      out.objects[d] = g.ids[s] >> 8;
    }
  }
}

}  // namespace ob::sim
