#include "render/isd_shader_source.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "gpu/glsl_compiler.h"
#include "render/spirv_cache.h"
#include "shaders/embedded_sources.h"

namespace isd::render {
namespace {

std::string literal(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", static_cast<float>(value));
  std::string s = text;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// prefix + index + suffix, built by appending: GCC 12 warns falsely (-Wrestrict) on
// `"literal" + std::to_string(..)`.
std::string name(const char* prefix, int index, const char* suffix = "") {
  std::string text(prefix);
  text += std::to_string(index);
  text += suffix;
  return text;
}

std::string vec3Literal(const std::array<double, 3>& v) {
  return "vec3(" + literal(v[0]) + ", " + literal(v[1]) + ", " + literal(v[2]) + ")";
}

// Column m of Q_l^m = Pbar_l^m / sin^m (background §3.3), with sqrt(2) folded into the seed for
// m > 0; each column needs only its last two values live. The column runs scaled,
// q~_l = s_l Q_l^m with s_l = s_{l-2} / (a_l b_l) (s_m = s_{m+1} = 1), which turns the
// recurrence Q_l = a_l (z Q_{l-1} - b_l Q_{l-2}) into q~_l = (alpha_l z) q~_{l-1} - q~_{l-2},
// alpha_l = a_l s_l / s_{l-1}: one multiply and one FMA a step instead of three operations. The
// 1/s_l goes into the envmap's literals (s_l stays within 0.88-1.8 up to L = 30).
struct Column {
  double seed = 0;
  std::vector<double> scale, alpha;  // s_l and alpha_l, l = 0..lmax (used from l = m + 2)
};

std::vector<Column> recurrenceColumns(int lmax) {
  std::vector<Column> columns(lmax + 1);
  double seed = 1.0 / std::sqrt(4.0 * M_PI);
  for (int m = 0; m <= lmax; ++m) {
    if (m > 0) seed *= std::sqrt((2.0 * m + 1.0) / (2.0 * m));
    Column& column = columns[m];
    column.seed = m == 0 ? seed : seed * std::sqrt(2.0);
    column.scale.assign(lmax + 1, 1.0);
    column.alpha.assign(lmax + 1, 0.0);
    for (int l = m + 2; l <= lmax; ++l) {
      const double ll = double(l) * l, mm = double(m) * m, l1 = double(l - 1) * (l - 1);
      const double a = std::sqrt((4.0 * ll - 1.0) / (ll - mm));
      const double b = std::sqrt((l1 - mm) / (4.0 * l1 - 1.0));
      column.scale[l] = column.scale[l - 2] / (a * b);
      column.alpha[l] = a * column.scale[l] / column.scale[l - 1];
    }
  }
  return columns;
}

// Advances column m's q~ (named q, previous qp, direction's z) from l - 1 to l.
void emitStep(std::ostringstream& glsl, const Column& column, int m, int l, const std::string& q,
              const std::string& qp, const std::string& z) {
  if (l == m + 1)
    glsl << "    " << qp << " = " << q << "; " << q << " = " << literal(std::sqrt(2.0 * m + 3.0)) << " * " << z << " * "
         << qp << ";\n";
  else if (l >= m + 2)
    glsl << "    { float q_next = fma(" << literal(column.alpha[l]) << " * " << z << ", " << q << ", -" << qp << "); " << qp
         << " = " << q << "; " << q << " = q_next; }\n";
}

// C_m + i S_m = (x + i y)^m, named c<m><suffix> and s<m><suffix>.
void emitPowers(std::ostringstream& glsl, int lmax, const std::string& x, const std::string& y, const std::string& suffix) {
  glsl << "  float c0" << suffix << " = 1.0, s0" << suffix << " = 0.0;\n";
  for (int m = 1; m <= lmax; ++m) {
    const std::string c = name("c", m - 1) + suffix, s = name("s", m - 1) + suffix;
    glsl << "  float c" << m << suffix << " = " << x << " * " << c << " - " << y << " * " << s << ", s" << m << suffix
         << " = " << x << " * " << s << " + " << y << " * " << c << ";\n";
  }
}

// envBands(s): bands[l] = E_l(s), each pair of orders accumulated as (q~ C_m) e'_l^m +
// (q~ S_m) e'_l^-m: eight operations, not nine. Used where E_L is needed at a point (the delta and
// cubature paths).
void emitEnvBands(std::ostringstream& glsl, const sh::ShCoefficientsRGB& env, const std::vector<Column>& columns) {
  const int lmax = env.lmax;
  glsl << "vec3 bands[kLmax + 1];\n"
       << "void envBands(vec3 s) {\n"
       << "  float x = s.x, y = s.y, z = s.z;\n";
  emitPowers(glsl, lmax, "x", "y", "");
  for (int l = 0; l <= lmax; ++l) glsl << "  bands[" << l << "] = vec3(0.0);\n";
  for (int m = 0; m <= lmax; ++m) {
    const Column& column = columns[m];
    glsl << "  {\n    float q_prev = 0.0, q = " << literal(column.seed) << ";\n";
    for (int l = m; l <= lmax; ++l) {
      emitStep(glsl, column, m, l, "q", "q_prev", "z");
      const int centre = l * (l + 1);
      auto over_scale = [&](const std::array<double, 3>& e) {  // e / s_l, for the scaled q~_l
        return vec3Literal({e[0] / column.scale[l], e[1] / column.scale[l], e[2] / column.scale[l]});
      };
      if (m == 0)
        glsl << "    bands[" << l << "] = fma(vec3(q), " << over_scale(env.rgb[centre]) << ", bands[" << l << "]);\n";
      else
        glsl << "    bands[" << l << "] = fma(vec3(q * c" << m << "), " << over_scale(env.rgb[centre + m])
             << ", fma(vec3(q * s" << m << "), " << over_scale(env.rgb[centre - m]) << ", bands[" << l << "]));\n";
    }
    glsl << "  }\n";
  }
  glsl << "}\n";
  glsl << "vec3 bandTotal() {\n  return bands[0]";
  for (int l = 1; l <= lmax; ++l) glsl << " + bands[" << l << "]";
  glsl << ";\n}\n";
}

// accumulateKernel<N>(cells, s0_, offset0, ...): the weighted basis functions of N lobes added to
// kernel_sh, K_l^k += w_l^m q~_l (C_k or S_k) (the 1/s_l waits for kernelDotEnv). N lobes a call
// so that each accumulator is read and written once for N multiply-adds (N = 2 measured fastest:
// docs/method.md). startKernel(cells, s0_, offset0) is the one-lobe form that assigns K instead.
void emitAccumulateKernel(std::ostringstream& glsl, int lmax, const std::vector<Column>& columns, int lobes,
                          bool start = false) {
  const char* lanes = "xyzw";
  glsl << "void " << (start ? "startKernel" : "accumulateKernel" + std::to_string(lobes)) << "(Cells cells";
  for (int d = 0; d < lobes; ++d) glsl << ", vec3 s" << d << "_, int offset" << d;
  glsl << ") {\n";
  for (int d = 0; d < lobes; ++d) {
    const std::string n = std::to_string(d), suffix = "_" + n;
    glsl << "  float x" << n << " = s" << n << "_.x, y" << n << " = s" << n << "_.y, z" << n << " = s" << n << "_.z;\n";
    for (int g = 0; 4 * g <= lmax; ++g)
      glsl << "  vec4 w" << g << suffix << " = groupWeights(cells, offset" << n << " + " << g << ");\n";
    emitPowers(glsl, lmax, "x" + n, "y" + n, suffix);
  }
  for (int m = 0; m <= lmax; ++m) {
    glsl << "  {\n";
    for (int d = 0; d < lobes; ++d) glsl << "    float qp" << d << " = 0.0, q" << d << " = " << literal(columns[m].seed) << ";\n";
    for (int l = m; l <= lmax; ++l) {
      for (int d = 0; d < lobes; ++d) {
        const std::string n = std::to_string(d);
        emitStep(glsl, columns[m], m, l, "q" + n, "qp" + n, "z" + n);
      }
      const int centre = l * (l + 1);
      std::string cosine = name("kernel_sh[", centre + m, "]"), sine = name("kernel_sh[", centre - m, "]");
      glsl << "    {";
      for (int d = 0; d < lobes; ++d) {
        const std::string n = std::to_string(d);
        const std::string weight = name("w", l / 4, "_") + n + "." + lanes[l % 4];
        const std::string c = name("c", m, "_") + n, s = name("s", m, "_") + n;
        if (m == 0) {
          cosine = start ? weight + " * q" + n : "fma(" + weight + ", q" + n + ", " + cosine + ")";
        } else {
          glsl << " float wq" << n << " = " << weight << " * q" << n << ";";
          cosine = start ? "wq" + n + " * " + c : "fma(wq" + n + ", " + c + ", " + cosine + ")";
          sine = start ? "wq" + n + " * " + s : "fma(wq" + n + ", " + s + ", " + sine + ")";
        }
      }
      glsl << "\n      kernel_sh[" << centre + m << "] = " << cosine << ";\n";
      if (m > 0) glsl << "      kernel_sh[" << centre - m << "] = " << sine << ";\n";
      glsl << "    }\n";
    }
    glsl << "  }\n";
  }
  glsl << "}\n";
}

// The table integral with its two sums swapped (linearity, after Funk-Hecke per lobe):
//   I = sum_l sum_m w_l^m E_l(R d_m) = sum_l sum_k e_l^k K_l^k,   K_l^k = sum_m w_l^m y_l^k(R d_m),
// K being the pixel's rotated kernel in SH, assembled from its rotated zonal lobes. A lobe then
// costs its basis functions and one weighted multiply-add each; the RGB multiply-adds with the
// envmap's coefficients happen once per pixel (kernelDotEnv) instead of once per lobe.
// accumulatePair(cells, s0_, s1_, offset): a mirror pair of lobes (docs/math.md §3.1), whose
// weights are equal: K_l^k += w_l^m (q~_l C_k + q~'_l C'_k) (and S), one set of table weights for
// the two lobes.
void emitAccumulatePair(std::ostringstream& glsl, int lmax, const std::vector<Column>& columns) {
  const char* lanes = "xyzw";
  glsl << "void accumulatePair(Cells cells, vec3 s0_, vec3 s1_, int offset) {\n";
  for (int g = 0; 4 * g <= lmax; ++g) glsl << "  vec4 w" << g << " = groupWeights(cells, offset + " << g << ");\n";
  for (int d = 0; d < 2; ++d) {
    const std::string n = std::to_string(d);
    glsl << "  float x" << n << " = s" << n << "_.x, y" << n << " = s" << n << "_.y, z" << n << " = s" << n << "_.z;\n";
    emitPowers(glsl, lmax, "x" + n, "y" + n, "_" + n);
  }
  for (int m = 0; m <= lmax; ++m) {
    glsl << "  {\n";
    for (int d = 0; d < 2; ++d) glsl << "    float qp" << d << " = 0.0, q" << d << " = " << literal(columns[m].seed) << ";\n";
    for (int l = m; l <= lmax; ++l) {
      for (int d = 0; d < 2; ++d) {
        const std::string n = std::to_string(d);
        emitStep(glsl, columns[m], m, l, "q" + n, "qp" + n, "z" + n);
      }
      const int centre = l * (l + 1);
      const std::string weight = name("w", l / 4, ".") + lanes[l % 4], k = std::to_string(m);
      if (m == 0) {
        glsl << "    kernel_sh[" << centre << "] = fma(" << weight << ", q0 + q1, kernel_sh[" << centre << "]);\n";
      } else {
        glsl << "    kernel_sh[" << centre + m << "] = fma(" << weight << ", fma(q1, c" << k << "_1, q0 * c" << k
             << "_0), kernel_sh[" << centre + m << "]);\n";
        glsl << "    kernel_sh[" << centre - m << "] = fma(" << weight << ", fma(q1, s" << k << "_1, q0 * s" << k
             << "_0), kernel_sh[" << centre - m << "]);\n";
      }
    }
    glsl << "  }\n";
  }
  glsl << "}\n";
}

// startPointKernel(s0_) assigns K = 2 y(s0) and accumulatePoints(s0_, s1_) adds y(s0) + y(s1):
// the adaptive path's 5-point cubature (shaders/isd.comp), weights 2:1:1:1:1 over 6, in the
// swapped order, K = sum_j w_j y(p_j), I = e . K / 6. The weights are the same for every band, so
// they go into the columns' seeds (the recurrence is linear in q): a point costs its basis
// functions and one multiply-add each, where envBands pays the RGB multiply-adds per point.
void emitPointKernel(std::ostringstream& glsl, int lmax, const std::vector<Column>& columns, bool start) {
  const int points = start ? 1 : 2;
  glsl << "void " << (start ? "startPointKernel(vec3 s0_" : "accumulatePoints(vec3 s0_, vec3 s1_") << ") {\n";
  for (int d = 0; d < points; ++d) {
    const std::string n = std::to_string(d);
    glsl << "  float x" << n << " = s" << n << "_.x, y" << n << " = s" << n << "_.y, z" << n << " = s" << n << "_.z;\n";
    emitPowers(glsl, lmax, "x" + n, "y" + n, "_" + n);
  }
  for (int m = 0; m <= lmax; ++m) {
    glsl << "  {\n";
    for (int d = 0; d < points; ++d)
      glsl << "    float qp" << d << " = 0.0, q" << d << " = " << literal(columns[m].seed * (start ? 2.0 : 1.0)) << ";\n";
    for (int l = m; l <= lmax; ++l) {
      for (int d = 0; d < points; ++d) {
        const std::string n = std::to_string(d);
        emitStep(glsl, columns[m], m, l, "q" + n, "qp" + n, "z" + n);
      }
      const int centre = l * (l + 1);
      const std::string k = std::to_string(m);
      const std::string cosine = name("kernel_sh[", centre + m, "]"), sine = name("kernel_sh[", centre - m, "]");
      if (start && m == 0) {
        glsl << "    " << cosine << " = q0;\n";
      } else if (start) {
        glsl << "    " << cosine << " = q0 * c" << k << "_0;\n";
        glsl << "    " << sine << " = q0 * s" << k << "_0;\n";
      } else if (m == 0) {
        glsl << "    " << cosine << " = " << cosine << " + (q0 + q1);\n";
      } else {
        glsl << "    " << cosine << " = fma(q1, c" << k << "_1, fma(q0, c" << k << "_0, " << cosine << "));\n";
        glsl << "    " << sine << " = fma(q1, s" << k << "_1, fma(q0, s" << k << "_0, " << sine << "));\n";
      }
    }
    glsl << "  }\n";
  }
  glsl << "}\n";
}

void emitKernelSh(std::ostringstream& glsl, const sh::ShCoefficientsRGB& env, const std::vector<Column>& columns) {
  const int lmax = env.lmax;
  glsl << "#define ISD_KERNEL_SH 1\n"
       << "float kernel_sh[(kLmax + 1) * (kLmax + 1)];\n";
  emitAccumulateKernel(glsl, lmax, columns, 1, true);
  emitAccumulateKernel(glsl, lmax, columns, 1);
  emitAccumulateKernel(glsl, lmax, columns, 2);
  emitAccumulatePair(glsl, lmax, columns);
  emitPointKernel(glsl, lmax, columns, true);
  emitPointKernel(glsl, lmax, columns, false);
  glsl << "vec3 kernelDotEnv() {\n  vec3 sum = vec3(0.0);\n";
  for (int l = 0; l <= lmax; ++l)
    for (int k = -l; k <= l; ++k) {
      const double scale = columns[std::abs(k)].scale[l];
      const auto& e = env.rgb[l * (l + 1) + k];
      glsl << "  sum = fma(vec3(kernel_sh[" << l * (l + 1) + k << "]), "
           << vec3Literal({e[0] / scale, e[1] / scale, e[2] / scale}) << ", sum);\n";
    }
  glsl << "  return sum;\n}\n";
}

}  // namespace

uint64_t fnv1a64(const std::string& bytes) {
  uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string generateEnvBandsGlsl(const sh::ShCoefficientsRGB& env) {
  const std::vector<Column> columns = recurrenceColumns(env.lmax);
  std::ostringstream glsl;
  glsl << "// Generated by src/render/isd_shader_source.cpp for lmax " << env.lmax << ": do not edit.\n"
       << "#ifndef ISD_ENV_BANDS_GLSL\n#define ISD_ENV_BANDS_GLSL\n";
  emitEnvBands(glsl, env, columns);
  emitKernelSh(glsl, env, columns);
  glsl << "#endif\n";
  return glsl.str();
}

namespace {

// The text of `function` (from its signature to the closing brace at column 0).
std::string functionBody(const std::string& glsl, const std::string& signature) {
  const size_t begin = glsl.find(signature);
  if (begin == std::string::npos) throw Error(ExitCode::kInternal, "generated ISD source lacks " + signature);
  return glsl.substr(begin, glsl.find("\n}\n", begin) - begin);
}

int64_t occurrences(const std::string& text, const std::string& token) {
  int64_t count = 0;
  for (size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + token.size())) ++count;
  return count;
}

}  // namespace

GeneratedShaderWork generatedShaderWork(int lmax) {
  const std::string glsl = generateEnvBandsGlsl(sh::ShCoefficientsRGB(lmax, sh::Window::kNone));
  const std::string first = functionBody(glsl, "void startKernel("), lobe = functionBody(glsl, "void accumulateKernel1(");
  const std::string two = functionBody(glsl, "void accumulateKernel2("), pair = functionBody(glsl, "void accumulatePair(");
  const std::string dot = functionBody(glsl, "vec3 kernelDotEnv(");
  // shaders/isd.comp around them: lobe() rotates d_m by the frame (a mat3 times a vec3: 9
  // multiplies, 6 adds); groupWeights blends four cells' vec4 (4 x 4 multiplies, 3 x 4 adds).
  constexpr int64_t kRotation = 15, kGroupWeights = 28;
  auto flops = [&](const std::string& body, int lobes) {
    if (occurrences(body, "vec3(") != 0)
      throw Error(ExitCode::kInternal, "the generated ISD source no longer has the shape generatedShaderWork counts");
    return lobes * kRotation + kGroupWeights * occurrences(body, "groupWeights(") + 2 * occurrences(body, "fma(") +
           occurrences(body, " * ") + occurrences(body, " - ") + occurrences(body, " + ") -
           occurrences(body, "groupWeights(");  // each call's integer offset + g is not a flop
  };
  GeneratedShaderWork work;
  work.flops_first_lobe = flops(first, 1);
  work.flops_per_lobe = flops(lobe, 1);
  work.flops_two_lobes = flops(two, 2);
  work.flops_per_pair = flops(pair, 2);
  work.flops_per_pixel = 6 * occurrences(dot, "fma(vec3(");  // RGB
  if (occurrences(dot, "fma(") != occurrences(dot, "fma(vec3("))
    throw Error(ExitCode::kInternal, "the generated ISD source no longer has the shape generatedShaderWork counts");
  return work;
}

GeneratedShader generatedIsdShader(const sh::ShCoefficientsRGB& env, const std::filesystem::path& cache_dir) {
  auto start = std::chrono::steady_clock::now();
  std::map<std::string, std::string> includes = shaders::embeddedSources();
  const std::string source = includes.at("isd.comp");
  includes["isd_env_bands.glsl"] = generateEnvBandsGlsl(env);
  // Spec constant kLmax must match the generated bands; it is set by the pass, not the source.
  const std::string key_text = source + includes["shared.h"] + includes["isd_env_bands.glsl"] + "glslang-spv1.5";
  const std::string key = std::to_string(fnv1a64(key_text));

  GeneratedShader shader;
  std::filesystem::path cache_file;
  if (!cache_dir.empty()) {
    cache_file = cache_dir / ("isd_L" + std::to_string(env.lmax) + "_" + key + ".spv");
    if (std::filesystem::exists(cache_file)) {
      if (auto cached = readSpirvCache(cache_file, fnv1a64(key_text))) {
        shader.spirv = std::move(*cached);
        shader.from_cache = true;
        return shader;
      }
      std::fprintf(stderr, "warning: shader cache %s is corrupt or stale; rebuilding it\n", cache_file.c_str());
    }
  }
  shader.spirv = gpu::compileComputeShader(source, includes, "isd.comp (generated, L=" + std::to_string(env.lmax) + ")");
  shader.generate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!cache_file.empty() && !writeSpirvCache(cache_file, fnv1a64(key_text), shader.spirv))
    std::fprintf(stderr, "warning: could not write shader cache %s\n", cache_file.c_str());
  return shader;
}

}  // namespace isd::render
