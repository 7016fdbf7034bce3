#include "ppo_tracking/export/c_export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "ppo_tracking/export/argument_recipe.hpp"
#include "ppo_tracking/io/atomic_file.hpp"

namespace ppo_tracking {

namespace {

// Per call, besides the argument and the two layer buffers: the frame,
// saved registers, spills and the realignment for wide vectors (gcc
// -fstack-usage on x86-64: 20 to 190 bytes from -O0 to -O3 -march=native);
// tanhf's own use (CTanh::Libm) comes on top.
constexpr int kFrameAllowance = 256;

void checkName(const std::string& name) {
  const bool valid = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                     std::all_of(name.begin(), name.end(), [](char c) {
                       return std::islower(static_cast<unsigned char>(c)) ||
                              std::isdigit(static_cast<unsigned char>(c)) || c == '_';
                     });
  if (!valid)
    throw std::invalid_argument("export name '" + name +
                                "' is not a C identifier of lower-case letters, digits and '_'");
}

// A file name fit for C comments and string literals.
std::string printable(std::string text) {
  for (char& c : text)
    if (!std::isprint(static_cast<unsigned char>(c)) || c == '"' || c == '\\' || c == '*') c = '_';
  return text;
}

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

// Exact: a float widened to double prints as a hexadecimal literal with all
// its bits.
std::string floatLiteral(float value) {
  char text[48];
  std::snprintf(text, sizeof text, "%af", static_cast<double>(value));
  return text;
}

std::string doubleLiteral(double value) {
  char text[48];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

std::string termCode(const ArgumentTerm& term) {
  switch (term.source) {
    case ArgumentTerm::Source::OutputSpeed:
      return "output_speed";
    case ArgumentTerm::Source::InputSpeed:
      return "input_speed";
    case ArgumentTerm::Source::Reference:
      return "reference[" + std::to_string(term.reference_index) + "]";
    case ArgumentTerm::Source::Constant:
      return doubleLiteral(term.constant);
  }
  return "";
}

void checkFinite(const Mlp<float>& actor) {
  const MlpShape& shape = actor.shape();
  const auto& parameters = actor.parameters();
  for (Eigen::Index i = 0; i < parameters.size(); ++i) {
    if (std::isfinite(parameters[i])) continue;
    int layer = 0;
    while (shape.weightOffset(layer + 1) <= i) ++layer;
    const bool bias = i >= shape.biasOffset(layer);
    throw std::invalid_argument(
        "actor layer " + std::to_string(layer) + (bias ? " bias " : " weight ") + "parameter " +
        std::to_string(i - (bias ? shape.biasOffset(layer) : shape.weightOffset(layer))) +
        " is not finite");
  }
}

// "static const float <array>[n] = {...};" with the values of `values(k)`.
template <typename Value>
void writeArray(std::ostringstream& out, const std::string& array, Eigen::Index n, Value value) {
  out << "static const float " << array << "[" << n << "] = {";
  for (Eigen::Index k = 0; k < n; ++k)
    out << (k % 6 == 0 ? "\n    " : " ") << floatLiteral(value(k)) << (k + 1 < n ? "," : "");
  out << "\n};\n\n";
}

// Eigen 3.4's generic_fast_tanh_float without FMA (MPL-2.0; its clamp is
// where the approximation reaches 1): what the engine's tanh computes.
const char* const kRationalTanh =
    R"(/* tanh(z) as the engine computes it: Eigen 3.4's 13/6-degree rational
   approximation (generic_fast_tanh_float), a couple of ulps from tanh,
   branch-free so that a layer's loop vectorises. NaN stays NaN. */
static float NAME_tanh(float z) {
  const float c = 7.90531110763549805f;
  const float x = z > c ? c : (z < -c ? -c : z);
  const float x2 = x * x;
  float p = x2 * -2.76076847742355e-16f + 2.00018790482477e-13f;
  float q = x2 * 1.19825839466702e-06f + 1.18534705686654e-04f;
  p = x2 * p + -8.60467152213735e-11f;
  p = x2 * p + 5.12229709037114e-08f;
  p = x2 * p + 1.48572235717979e-05f;
  p = x2 * p + 6.37261928875436e-04f;
  p = x2 * p + 4.89352455891786e-03f;
  p = x * p;
  q = x2 * q + 2.26843463243900e-03f;
  q = x2 * q + 4.89352518554385e-03f;
  return z < 0.0004f && z > -0.0004f ? z : p / q;
}

)";

std::string tanhFunction(const std::string& name) {
  std::string code = kRationalTanh;
  code.replace(code.find("NAME_tanh"), 9, name + "_tanh");
  return code;
}

std::string activationCode(Activation activation, const std::string& buffer, int outputs,
                           const std::string& tanh) {
  const std::string loop = "  for (i = 0; i < " + std::to_string(outputs) + "; ++i) ";
  switch (activation) {
    case Activation::Tanh:
      return loop + buffer + "[i] = " + tanh + "(" + buffer + "[i]);\n";
    case Activation::Relu:
      return loop + buffer + "[i] = " + buffer + "[i] > 0.0f ? " + buffer + "[i] : 0.0f;\n";
    case Activation::NegativeRelu:
      return loop + buffer + "[i] = " + buffer + "[i] > 0.0f ? -" + buffer + "[i] : 0.0f;\n";
    case Activation::Linear:
      return "";
  }
  throw std::invalid_argument("unknown activation");
}

struct Layout {
  std::string name;   // symbol prefix
  std::string macro;  // macro prefix
  ArgumentLayout argument;
  const MlpShape& shape;
  int even_width;  // largest output of layers 0, 2, ...
  int odd_width;   // of layers 1, 3, ... (1 when there are none)
  int stack_bytes;
  CTanh tanh;
};

std::string signature(const Layout& l) {
  const std::string head = "float " + l.name + "_capacity_torque(";
  return head + "double input_speed, double output_speed,\n" + std::string(head.size(), ' ') +
         "const double reference[" + l.macro + "_REFERENCE_VALUES], int* status)";
}

std::string headerText(const Layout& l, const std::string& origin) {
  const int n = l.argument.horizon();
  std::ostringstream out;
  out << "/* " << l.name << ".h: generated by ppo_tracking's export_policy from\n   " << origin
      << ". Do not edit.\n\n"
      << "   Policy " << l.argument.name() << ": the mean of the actor " << l.shape.describe()
      << "\n   on the argument " << l.argument.name()
      << " (PROTOCOL.md), centred by w_in = " << l.argument.centring().input_speed
      << ", w_out = " << l.argument.centring().output_speed << ".\n\n"
      << "   Plain C99: no allocation, no global state (the weights are static const),\n"
      << "   re-entrant. Of <math.h> it uses isfinite"
      << (l.tanh == CTanh::Libm ? " and tanhf (link libm)" : " only (a macro: no library)") << ".\n"
      << "   Compiles warning-free with gcc -std=c99 -Wall -Wextra -pedantic, also with\n"
      << "   -ffreestanding -fno-builtin"
      << (l.tanh == CTanh::Libm ? " (the target's libm provides tanhf)" : " -nostdlib")
      << ". Do not use -ffast-math: it\n"
      << "   removes the isfinite checks. The argument is computed in IEEE double\n"
      << "   (FLT_EVAL_METHOD 0, as on SSE and ARM VFP) and rounded to float, as\n"
      << "   ppo_tracking does. */\n"
      << "#ifndef " << l.macro << "_H\n#define " << l.macro << "_H\n\n"
      << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
      << "#define " << l.macro << "_ARGUMENT \"" << l.argument.name() << "\"\n"
      << "#define " << l.macro << "_ORIGIN \"" << origin << "\"\n"
      << "#define " << l.macro << "_HORIZON " << n << " /* N */\n"
      << "#define " << l.macro << "_REFERENCE_VALUES " << n + 1 << " /* r_k .. r_k+N */\n"
      << "/* Upper bound of the function's stack use in bytes"
      << (l.tanh == CTanh::Libm ? ", tanhf's excluded" : "") << ": the\n"
      << "   argument and the layer buffers of " << l.even_width << " and " << l.odd_width
      << " floats, plus " << kFrameAllowance << " for the frame. */\n"
      << "#define " << l.macro << "_STACK_BYTES " << l.stack_bytes << "\n\n"
      << "/* *status after a call */\n"
      << "#define " << l.macro << "_OK 0\n"
      << "/* an input is not finite, or an argument entry overflows float */\n"
      << "#define " << l.macro << "_INVALID_INPUT 1\n"
      << "/* the network's output is not finite */\n"
      << "#define " << l.macro << "_INVALID_OUTPUT 2\n\n"
      << "/* T_cap = max(0, u), u the policy's mean action for the plant state\n"
      << "   (input_speed w_in, output_speed w_out, rad/s) and the reference values\n"
      << "   r_k .. r_k+N. On invalid input or output it returns 0 and sets *status\n"
      << "   to the reason; status may be NULL. */\n"
      << signature(l) << ";\n\n"
      << "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << l.macro << "_H */\n";
  return out.str();
}

std::string sourceText(const Layout& l, const Mlp<float>& actor, const std::string& origin) {
  const std::vector<ArgumentEntry> recipe = argumentRecipe(l.argument);
  std::ostringstream out;
  out << "/* " << l.name << ".c: generated by ppo_tracking's export_policy from\n   " << origin
      << ". Do not edit. */\n"
      << "#include \"" << l.name << ".h\"\n\n#include <math.h>\n\n"
      << "/* Layer l maps I inputs to O outputs, z = W a + b. Its weight is stored\n"
      << "   input-major, weight[i * O + j] = W(j, i), so that the inner loop runs\n"
      << "   along memory (and vectorises without reassociating sums). */\n";
  for (int layer = 0; layer < l.shape.layers(); ++layer) {
    const auto weight = actor.weight(layer);  // column-major: W(j, i) at i * O + j
    const auto bias = actor.bias(layer);
    const std::string prefix = l.name + "_layer" + std::to_string(layer);
    writeArray(out, prefix + "_weight", weight.size(),
               [&](Eigen::Index k) { return weight.data()[k]; });
    writeArray(out, prefix + "_bias", bias.size(), [&](Eigen::Index k) { return bias[k]; });
  }
  if (l.tanh == CTanh::Rational) out << tanhFunction(l.name);
  out << "/* z = W a + b, the bias added last as the engine adds it */\n"
      << "static void " << l.name
      << "_affine(const float* weight, const float* bias, int inputs, int outputs,\n"
      << std::string(l.name.size() + 20, ' ') << "const float* a, float* z) {\n"
      << "  int i, j;\n"
      << "  for (j = 0; j < outputs; ++j) z[j] = weight[j] * a[0];\n"
      << "  for (i = 1; i < inputs; ++i) {\n"
      << "    const float a_i = a[i];\n"
      << "    const float* column = weight + (long)i * outputs;\n"
      << "    for (j = 0; j < outputs; ++j) z[j] += column[j] * a_i;\n"
      << "  }\n"
      << "  for (j = 0; j < outputs; ++j) z[j] += bias[j];\n}\n\n";
  out << signature(l) << " {\n"
      << "  float argument[" << recipe.size() << "];\n"
      << "  float even[" << l.even_width << "]; /* outputs of layers 0, 2, ... */\n"
      << "  float odd[" << l.odd_width << "];  /* outputs of layers 1, 3, ... */\n"
      << "  float u;\n  int i;\n";
  for (std::size_t i = 0; i < recipe.size(); ++i)
    out << "  argument[" << i << "] = (float)(" << termCode(recipe[i].minuend) << " - "
        << termCode(recipe[i].subtrahend) << ");\n";
  out << "  for (i = 0; i < " << recipe.size() << "; ++i) {\n"
      << "    if (!isfinite(argument[i])) {\n"
      << "      if (status) *status = " << l.macro << "_INVALID_INPUT;\n"
      << "      return 0.0f;\n    }\n  }\n";
  std::string input = "argument";
  for (int layer = 0; layer < l.shape.layers(); ++layer) {
    const std::string output = layer % 2 == 0 ? "even" : "odd";
    const std::string prefix = l.name + "_layer" + std::to_string(layer);
    out << "  " << l.name << "_affine(" << prefix << "_weight, " << prefix << "_bias, "
        << l.shape.layerInputs(layer) << ", " << l.shape.layerOutputs(layer) << ", " << input
        << ", " << output << ");\n"
        << activationCode(l.shape.activations[layer], output, l.shape.layerOutputs(layer),
                          l.tanh == CTanh::Libm ? "tanhf" : l.name + "_tanh");
    input = output;
  }
  out << "  u = " << input << "[0];\n"
      << "  if (!isfinite(u)) {\n"
      << "    if (status) *status = " << l.macro << "_INVALID_OUTPUT;\n"
      << "    return 0.0f;\n  }\n"
      << "  if (status) *status = " << l.macro << "_OK;\n"
      << "  return u > 0.0f ? u : 0.0f;\n}\n";
  return out.str();
}

}  // namespace

CExport exportC(const PolicyWeights& weights, const std::string& name, const std::string& origin,
                CTanh tanh) {
  checkName(name);
  const ArgumentLayout argument(weights.argument_kind, weights.horizon, weights.centring);
  const MlpShape& shape = weights.actor.shape();
  if (shape.inputs() != argument.dimension() || shape.outputs() != 1)
    throw std::invalid_argument("actor " + shape.describe() + " does not map the " +
                                std::to_string(argument.dimension()) + " entries of " +
                                argument.name() + " to one action");
  checkFinite(weights.actor);
  int widths[2] = {1, 1};  // of the even and the odd layers' buffer
  for (int layer = 0; layer < shape.layers(); ++layer)
    widths[layer % 2] = std::max(widths[layer % 2], shape.layerOutputs(layer));
  const int stack_bytes =
      static_cast<int>(sizeof(float)) * (argument.dimension() + widths[0] + widths[1]) +
      kFrameAllowance;
  const Layout layout{name, upper(name), argument, shape, widths[0], widths[1], stack_bytes, tanh};
  const std::string described = printable(origin);
  return {headerText(layout, described), sourceText(layout, weights.actor, described)};
}

void writeCExport(const CExport& exported, const std::string& directory, const std::string& name) {
  const std::filesystem::path folder(directory);
  writeFileAtomically((folder / (name + ".h")).string(), exported.header);
  writeFileAtomically((folder / (name + ".c")).string(), exported.source);
}

}  // namespace ppo_tracking
