// firmware/gen_expected.cpp — host program: writes the expected bit patterns of the Cortex-M4F
// suite (firmware/cases.hpp) as a C++ header.
//
//   rotkit_fw_expected <output.hpp>
//
// The values written are the HOST compiler's constant evaluations (`constexpr` arrays below). As
// a cross-check, the program also evaluates every case at run time on the host, with inputs read
// through volatile, and refuses to write anything (exit status 1) if any word differs: then the
// host itself breaks rotkit's compile-time == run-time guarantee and the target comparison would
// be meaningless. The header is written to <output>.tmp and renamed, so a failed run leaves no
// partial file for the build to pick up.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>

#include "cases.hpp"

namespace {

using rotkit_fw::family;
using rotkit_fw::table;

void write_array(std::FILE* out, const char* name, const std::uint32_t* data, std::size_t n, const char* what) {
  std::fprintf(out, "// %s: %zu words\ninline constexpr std::uint32_t %s[%zu] = {", what, n, name, n);
  for (std::size_t i = 0; i < n; ++i) {
    std::fprintf(out, "%s0x%08lxu,", i % 8 == 0 ? "\n    " : " ", static_cast<unsigned long>(data[i]));
  }
  std::fprintf(out, "\n};\n\n");
}

// Host run time, inputs opaque: must equal the host's constant evaluation.
template <family F, std::size_t N>
std::size_t run_time_mismatches(const std::array<std::uint32_t, N>& constant) {
  constexpr rotkit_fw::family_info fi = rotkit_fw::info(F);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < fi.cases; ++i) {
    rotkit_fw::input in = rotkit_fw::make_input(F, i);
    for (std::uint64_t& w : in.u) {
      volatile std::uint64_t opaque = w;
      w = opaque;
    }
    const rotkit_fw::words w = rotkit_fw::evaluate(F, in, i);
    for (std::size_t k = 0; k < fi.words; ++k) {
      if (w.w[k] != constant[i * fi.words + k]) {
        if (bad < 5) {
          std::fprintf(stderr, "host run time != host compile time: %s case %zu word %zu: 0x%08lx != 0x%08lx\n",
                       fi.name, i, k, static_cast<unsigned long>(w.w[k]),
                       static_cast<unsigned long>(constant[i * fi.words + k]));
        }
        ++bad;
      }
    }
  }
  return bad;
}

template <std::size_t... I>
std::size_t write_families(std::FILE* out, std::index_sequence<I...>) {
  std::size_t bad = 0;
  (
      [&] {
        constexpr family F = static_cast<family>(I);
        static constexpr auto constant = rotkit_fw::compute<F>();  // host compile time
        bad += run_time_mismatches<F>(constant);
        const std::string name = "family_" + std::to_string(I);
        write_array(out, name.c_str(), constant.data(), constant.size(), rotkit_fw::info(F).name);
      }(),
      ...);
  std::fprintf(out, "inline constexpr const std::uint32_t* families[%zu] = {", sizeof...(I));
  ((std::fprintf(out, "%sfamily_%zu", I == 0 ? "" : ", ", I)), ...);
  std::fprintf(out, "};\ninline constexpr std::size_t family_sizes[%zu] = {", sizeof...(I));
  (std::fprintf(out, "%s%zu", I == 0 ? "" : ", ", rotkit_fw::compute<static_cast<family>(I)>().size()), ...);
  std::fprintf(out, "};\n\n");
  return bad;
}

template <std::size_t... I>
std::size_t write_tables(std::FILE* out, std::index_sequence<I...>) {
  std::size_t bad = 0;
  (
      [&] {
        constexpr table T = static_cast<table>(I);
        static constexpr auto constant = rotkit_fw::table_constant<T>();  // host compile time
        // Host run time with an opaque range.
        volatile std::int64_t den = 1;
        const rotkit::lut::turn_range full{0, 1, den};
        const rotkit::lut::turn_range quarter{0, 1, 4 * den};
        const auto run = rotkit_fw::table_words(rotkit_fw::generate<T>(full, quarter));
        for (std::size_t k = 0; k < run.size(); ++k) {
          if (run[k] != constant[k]) {
            if (bad < 5)
              std::fprintf(stderr, "host run time != host compile time: %s word %zu\n", rotkit_fw::table_name(T), k);
            ++bad;
          }
        }
        const std::string name = "table_" + std::to_string(I);
        write_array(out, name.c_str(), constant.data(), constant.size(), rotkit_fw::table_name(T));
      }(),
      ...);
  std::fprintf(out, "inline constexpr const std::uint32_t* tables[%zu] = {", sizeof...(I));
  ((std::fprintf(out, "%stable_%zu", I == 0 ? "" : ", ", I)), ...);
  std::fprintf(out, "};\ninline constexpr std::size_t table_sizes[%zu] = {", sizeof...(I));
  (std::fprintf(out, "%s%zu", I == 0 ? "" : ", ", rotkit_fw::table_constant<static_cast<table>(I)>().size()), ...);
  std::fprintf(out, "};\n\n");
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <output.hpp>\n", argc > 0 ? argv[0] : "rotkit_fw_expected");
    return 2;
  }
  const std::string path = argv[1];
  const std::string tmp = path + ".tmp";
  std::FILE* out = std::fopen(tmp.c_str(), "w");
  if (out == nullptr) {
    std::perror(tmp.c_str());
    return 2;
  }
  std::fprintf(out,
               "// Generated by rotkit_fw_expected (firmware/gen_expected.cpp): the host compiler's constant\n"
               "// evaluation of every case of firmware/cases.hpp. Do not edit.\n"
               "// Host compiler: %s\n"
               "#ifndef ROTKIT_FIRMWARE_EXPECTED_HPP\n#define ROTKIT_FIRMWARE_EXPECTED_HPP\n\n"
               "#include <cstddef>\n#include <cstdint>\n\nnamespace rotkit_fw {\nnamespace expected {\n\n",
               __VERSION__);
  std::size_t bad = write_families(out, std::make_index_sequence<rotkit_fw::family_count>{});
  bad += write_tables(out, std::make_index_sequence<rotkit_fw::table_count>{});
  std::fprintf(out, "}  // namespace expected\n}  // namespace rotkit_fw\n\n#endif\n");
  if (std::fclose(out) != 0 || bad != 0) {
    std::fprintf(stderr, "rotkit_fw_expected: %zu host mismatches; nothing written\n", bad);
    std::remove(tmp.c_str());
    return 1;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::perror(path.c_str());
    std::remove(tmp.c_str());
    return 2;
  }
  return 0;
}
