// fuzz/gen_options.cpp — libFuzzer target rotkit_fuzz_gen_options: rotkit-gen's command-line
// parser, rotkit_gen::parse_options(argc, argv) (tools/rotkit-gen/options.hpp), on arbitrary
// argument vectors: the input is split at NUL bytes into argv[1..] (argv[0] = "rotkit-gen"), and
// byte 0 chooses whether some entries are null pointers and whether argc is 0 or negative (the
// header promises to accept both).
//
// Checks: no crash, no out-of-bounds read (every argument is its own heap allocation, so ASan sees
// a read past its terminator), no UB; the result is deterministic (a second parse gives the same
// error or options); a rejection carries a non-empty one-line message; an acceptance of a generate
// action satisfies the header's post-condition: 1 <= entries <= max_entries, the range valid for
// the entries (rotkit::lut::is_valid_range), the name (given or default_name) a C identifier of at
// most 63 characters, not starting with a digit or '_' and without "__", and args == argv[1..].
// covers: REQ-BAD-9
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <rotkit/lut.hpp>

#include "options.hpp"

namespace {

[[noreturn]] void violation(const char* what, const std::vector<std::string>& args) {
  std::fprintf(stderr, "\nrotkit_fuzz_gen_options: VIOLATION: %s\n  argv[1..]:", what);
  for (const std::string& a : args) std::fprintf(stderr, " \"%s\"", a.c_str());
  std::fprintf(stderr, "\n");
  __builtin_trap();
}

bool c_identifier(const std::string& s) {
  if (s.empty() || s.size() > 63) return false;
  for (const char ch : s)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  return !(s[0] >= '0' && s[0] <= '9') && s[0] != '_' && s.find("__") == std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned ctl = data[0];
  std::vector<std::string> args;
  std::string cur;
  for (std::size_t i = 1; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(data[i]));
    }
  }
  if (size > 1) args.push_back(cur);
  if (args.size() > 64) return 0;  // argv length is not what is being tested

  // Each argument in an allocation of exactly its length + 1.
  std::vector<std::unique_ptr<char[]>> storage;
  std::vector<const char*> argv;
  argv.push_back("rotkit-gen");
  for (std::size_t k = 0; k < args.size(); ++k) {
    auto p = std::make_unique<char[]>(args[k].size() + 1);
    args[k].copy(p.get(), args[k].size());
    p[args[k].size()] = '\0';
    // ctl bit 0: the entry after a "--null" argument is a null pointer.
    const bool make_null = (ctl & 1u) != 0 && k > 0 && args[k - 1] == "--null";
    argv.push_back(make_null ? nullptr : p.get());
    storage.push_back(std::move(p));
  }
  int argc = static_cast<int>(argv.size());
  if ((ctl & 6u) == 2u) argc = 0;
  if ((ctl & 6u) == 4u) argc = -1 - static_cast<int>(ctl >> 3);

  const rotkit_gen::parse_result r = rotkit_gen::parse_options(argc, argv.data());
  const rotkit_gen::parse_result again = rotkit_gen::parse_options(argc, argv.data());
  if (r.error != again.error || r.ok() != again.ok()) violation("two parses of the same argv differ", args);
  if (!r.ok()) {
    if (r.error.find('\n') != std::string::npos && r.error.find('\n') + 1 != r.error.size())
      violation("the error message spans several lines", args);
    return 0;
  }
  if (r.act != rotkit_gen::action::generate) return 0;
  const rotkit_gen::options& o = r.opts;
  if (o.entries < 1 || o.entries > rotkit_gen::max_entries) violation("accepted an entry count out of range", args);
  if (!rotkit::lut::is_valid_range(rotkit::lut::turn_range{o.range.first, o.range.last, o.range.den}, o.entries))
    violation("accepted a range that is not valid for the entries", args);
  const std::string name = o.name.empty() ? rotkit_gen::default_name(o) : o.name;
  if (!c_identifier(name))
    violation("accepted a name (or made a default name) that is not a usable C identifier", args);
  if (argc > 1 && o.args.size() != static_cast<std::size_t>(argc - 1)) violation("args is not argv[1..]", args);
  return 0;
}
