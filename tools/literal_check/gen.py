#!/usr/bin/env python3
"""Brute-force checker for rotkit::detail::literal_value (include/rotkit/detail/parse_literal.hpp).

Generates literal spellings (random decimal, exact double/float midpoints and their neighbours,
hundreds of digits, hex floats, hex/octal/binary/decimal integers, digit separators, range edges),
writes them to case files, one line per case,

    LC_DOUBLE(1.5, 0x3p-1, 1.5)       i.e. static_assert(1.5_lcd == 0x3p-1 && 1.5_lcd == 1.5)

where 1.5_lcd is rotkit::detail::literal_value<double, '1','.','5'> (see literal_check.cpp),
comparing with a reference rounded here with exact rational arithmetic and with the compiler's
own conversion of the same literal (two independent oracles), and compiles literal_check.cpp on
each case file with g++ and clang++-19 at their default constexpr limits. Literals outside the
type's range must fail to compile with the "rotkit: ... out of range for the type" message.
Reports pass/fail counts.

    python3 tools/literal_check/gen.py [--cases N] [--seed S] [--jobs J] [--keep DIR] [--cost]

--cost instead measures constexpr cost of worst cases (smallest -fconstexpr-steps / -fconstexpr-
ops-limit that still compiles). Exit status 0 iff everything passed.
"""
import argparse
import concurrent.futures
import os
import random
import re
import struct
import subprocess
import sys
import tempfile
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
INCLUDE = os.path.normpath(os.path.join(HERE, "..", "..", "include"))
COMPILERS = ["g++", "clang++-19"]
FLAGS = ["-std=c++17", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wsign-conversion",
         "-Wshadow", "-Wdouble-promotion", "-Wold-style-cast", "-Werror", "-fno-exceptions",
         "-fno-rtti", "-fsyntax-only", "-I" + INCLUDE]
ERROR_LIMITS = {"g++": ["-fmax-errors=0"], "clang++-19": ["-ferror-limit=0"]}

# (p, qmin, qmax): values M * 2^q, 0 < M < 2^p
FORMATS = {"double": (53, -1074, 971), "float": (24, -149, 104)}


# ---- reference: exact value of a spelling and its correctly rounded binary value ---------------

def exact_value(sp):
    """Exact Fraction of a C++ literal spelling (no suffix)."""
    s = sp.replace("'", "")
    low = s.lower()
    if low.startswith("0x"):
        body = low[2:]
        if "p" in body:
            mant, ex = body.split("p")
            ex = int(ex)
        else:
            mant, ex = body, 0
        if "." in mant:
            ip, fp = mant.split(".")
        else:
            ip, fp = mant, ""
        digits = (ip + fp) or "0"
        return Fraction(int(digits, 16)) * Fraction(2) ** (ex - 4 * len(fp))
    if low.startswith("0b"):
        return Fraction(int(low[2:], 2))
    if low.startswith("0") and not any(c in low for c in ".e"):
        return Fraction(int(low, 8))
    if "e" in low:
        mant, ex = low.split("e")
        ex = int(ex)
    else:
        mant, ex = low, 0
    if "." in mant:
        ip, fp = mant.split(".")
    else:
        ip, fp = mant, ""
    digits = (ip + fp) or "0"
    return Fraction(int(digits)) * Fraction(10) ** (ex - len(fp))


def round_exact(v, fmt):
    """Correctly rounded (ties to even) M, q of Fraction v > 0, or 'overflow' / 'underflow'."""
    p, qmin, qmax = FORMATS[fmt]
    e = v.numerator.bit_length() - v.denominator.bit_length()
    if Fraction(2) ** e > v:
        e -= 1
    q = max(e - p + 1, qmin)
    scaled = v / Fraction(2) ** q
    m = scaled.numerator // scaled.denominator
    rest = scaled - m
    if rest > Fraction(1, 2) or (rest == Fraction(1, 2) and m % 2 == 1):
        m += 1
    if m == 2 ** p:
        m //= 2
        q += 1
    if m == 0:
        return "underflow"
    if q > qmax:
        return "overflow"
    return m, q


def reference(sp, fmt):
    v = exact_value(sp)
    if v == 0:
        return (0, 0)
    return round_exact(v, fmt)


def hexlit(m, q, fmt):
    return "0x%xp%d%s" % (m, q, "f" if fmt == "float" else "")


# ---- spellings ---------------------------------------------------------------------------------

def add_separators(rng, sp):
    """Inserts ' between some pairs of adjacent digits of a spelling (as C++ allows)."""
    low = sp.lower()
    hexdigits = "0123456789abcdef" if low.startswith("0x") else "0123456789"
    out = [sp[0]]
    in_exp = False
    for prev, ch in zip(sp, sp[1:]):
        if prev.lower() == ("p" if hexdigits != "0123456789" else "e"):
            in_exp = True
        digits = "0123456789" if in_exp else hexdigits
        if prev.lower() in digits and ch.lower() in digits and rng.random() < 0.3:
            out.append("'")
        out.append(ch)
    return "".join(out)


def spell_decimal(rng, digits, e10, style=None):
    """A spelling of int(digits) * 10^e10 (digits: string, no leading zero unless '0')."""
    style = style or rng.choice(["sci", "sci", "point", "plain", "lead"])
    n = len(digits)
    if style == "sci":  # d.ddd e X
        ex = e10 + n - 1
        mant = digits[0] + ("." + digits[1:] if n > 1 else rng.choice(["", "."]))
        return mant + rng.choice(["e", "E"]) + ("%+d" % ex if rng.random() < 0.3 else "%d" % ex)
    if style == "point" and -40 <= e10 < 0:  # digits with a point inside or leading zeros
        k = -e10
        if k < n:
            return digits[:n - k] + "." + digits[n - k:]
        return rng.choice(["0", ""]) + "." + "0" * (k - n) + digits
    if style == "lead":  # integer mantissa, exponent
        return digits + rng.choice(["e", "E"]) + "%d" % e10
    if 0 <= e10 <= 30:
        return digits + "0" * e10 + rng.choice(["", ".", ".0"])
    return digits + "e%d" % e10


def exact_decimal(v):
    """Digits and exponent of a dyadic Fraction v > 0: v = int(digits) * 10^e."""
    k = 0
    den = v.denominator
    while den % 2 == 0:
        den //= 2
        k += 1
    assert den == 1
    num = v.numerator * 5 ** k
    e = -k
    while num % 10 == 0:
        num //= 10
        e += 1
    return str(num), e


def random_binary_value(rng, fmt, sub_bias=0.1):
    p, qmin, qmax = FORMATS[fmt]
    if rng.random() < sub_bias:
        m = rng.randrange(1, 2 ** (p - 1))
        q = qmin
    else:
        m = rng.randrange(2 ** (p - 1), 2 ** p)
        q = rng.randrange(qmin, qmax + 1)
    if rng.random() < 0.05:
        m = 2 ** (p - 1)  # a power of two
    if rng.random() < 0.03:
        m = 2 ** p - 1
    return m, q


def midpoint_cases(rng, fmt):
    """The exact midpoint above a random value, and neighbours just above / below."""
    m, q = random_binary_value(rng, fmt)
    p, qmin, qmax = FORMATS[fmt]
    if m == 2 ** p - 1 and q == qmax:
        m -= 1  # the midpoint above DBL_MAX overflows; covered by the edge cases
    mid = (Fraction(m) + Fraction(1, 2)) * Fraction(2) ** q
    digits, e = exact_decimal(mid)
    out = [spell_decimal(rng, digits, e)]
    pad = rng.choice([1, 3, 10, 40])  # 40: more than 800 digits for long midpoints -> sticky digit
    out.append(spell_decimal(rng, digits + "0" * (pad - 1) + "1", e - pad))  # just above
    below = str(int(digits) * 10 ** pad - 1)
    out.append(spell_decimal(rng, below, e - pad))  # just below
    # a short approximation (17 / 9 significant digits and a bit more)
    keep = rng.randint(1, min(len(digits), 30))
    out.append(spell_decimal(rng, digits[:keep], e + len(digits) - keep))
    return out


def random_decimal(rng, fmt):
    n = rng.choice([1, 1, 2, 3, 5, 8, 12, 15, 16, 17, 18, 20, 25, 30, 40])
    digits = str(rng.randint(1, 9)) + "".join(rng.choice("0123456789") for _ in range(n - 1))
    lo, hi = (-323, 308) if fmt == "double" else (-45, 38)
    lead = rng.randint(lo, hi)
    return spell_decimal(rng, digits, lead - (n - 1))


def long_decimal(rng, fmt):
    n = rng.choice([41, 60, 100, 200, 500, 790, 800, 801, 850, 1200])
    digits = str(rng.randint(1, 9)) + "".join(rng.choice("0123456789") for _ in range(n - 1))
    lo, hi = (-323, 308) if fmt == "double" else (-45, 38)
    lead = rng.randint(lo, hi)
    return spell_decimal(rng, digits, lead - (n - 1), rng.choice(["sci", "lead"]))


def random_hexfloat(rng, fmt):
    n = rng.randint(1, 24)
    hd = "".join(rng.choice("0123456789abcdefABCDEF") for _ in range(n))
    if rng.random() < 0.8:
        k = rng.randint(0, n)
        hd = hd[:k] + "." + hd[k:]
    limit = 1000 if fmt == "double" else 100
    ex = rng.randint(-limit, limit)
    return (rng.choice(["0x", "0X"]) + hd + rng.choice(["p", "P"]) +
            ("%+d" % ex if rng.random() < 0.3 else "%d" % ex))


def random_integer(rng):
    kind = rng.choice(["dec", "dec", "hex", "oct", "bin", "near53"])
    if kind == "near53":  # integers around 2^53 / 2^24 and powers of two: halfway cases
        base = 2 ** rng.choice([24, 25, 53, 54, 60, 64, 70])
        return str(base + rng.randint(-5, 5))
    nbits = rng.choice([1, 8, 24, 25, 32, 53, 54, 63, 64, 65, 100, 130])
    v = rng.randrange(1, 2 ** nbits)
    if kind == "dec":
        return str(v)
    if kind == "hex":
        return rng.choice(["0x", "0X"]) + ("%x" % v if rng.random() < .5 else "%X" % v)
    if kind == "oct":
        return "0" + "%o" % v
    return rng.choice(["0b", "0B"]) + bin(v)[2:]


def edge_cases(fmt):
    """Range edges and fixed spellings (valid and invalid)."""
    p, qmin, qmax = FORMATS[fmt]
    maxv = Fraction(2 ** p - 1) * Fraction(2) ** qmax
    ulp_top = Fraction(2) ** qmax
    tiny = Fraction(2) ** qmin
    out = []
    for v in [maxv, maxv + ulp_top / 2, tiny, tiny / 2, Fraction(2) ** (qmin + p - 1)]:
        d, e = exact_decimal(v)
        out.append(spell_decimal(random.Random(1), d, e, "sci"))
        out.append(spell_decimal(random.Random(1), d + "0" * 9 + "1", e - 10, "sci"))
        below = str(int(d) * 10 ** 10 - 1)
        out.append(spell_decimal(random.Random(1), below, e - 10, "sci"))
    out += ["0", "00", "0.0", ".0", "0e0", "0x0", "0x0p0", "0b0", "0'0", "1", "1.", ".5", "5.",
            "1e0", "1E+0", "1e-0", "0x.8P-1", "0x1.8p3", "0X1P-2", "1'000'000", "0b1'0'1",
            "0'17", "0.000'000'1", "1e1'0", "1e-1'0"]
    if fmt == "double":
        out += ["2.2250738585072011e-308", "2.2250738585072012e-308", "4.9406564584124654e-324",
                "2.4703282292062328e-324", "2.4703282292062327e-324", "1.7976931348623157e308",
                "1.7976931348623158e308", "1.7976931348623159e308", "1e308", "1e309", "1e-324",
                "1e-400", "1e400", "0x1p1024", "0x1p-1075", "0x1.0000000000001p-1075", "0x1p-1074",
                "0x1.fffffffffffff8p1023", "0x1.fffffffffffff7ffp1023", "179" + "0" * 306,
                "3.14159265358979323846264338327950288419716939937510582097494459"]
    else:
        out += ["3.4028234663852886e38", "3.4028235677973366e38", "3.4028235677973367e38",
                "1.4012984643e-45", "7.0064923216240861e-46", "7.0064923216240862e-46",
                "1.1754943508e-38", "1e39", "1e-46", "0x1p128", "0x1.fffffep127", "0x1.ffffffp127",
                "0x1p-150", "0x1.000002p-150", "16777217", "16777219"]
    return out


def generate(n, seed):
    rng = random.Random(seed)
    cases = []  # (fmt, spelling)
    for fmt in ("double", "float"):
        cases += [(fmt, s) for s in edge_cases(fmt)]
    while len(cases) < n:
        if rng.random() < 0.15:  # digit separators on some of the generated spellings
            cases[-1] = (cases[-1][0], add_separators(rng, cases[-1][1]))
        fmt = "double" if rng.random() < 0.65 else "float"
        r = rng.random()
        if r < 0.35:
            cases += [(fmt, s) for s in midpoint_cases(rng, fmt)]
        elif r < 0.65:
            cases.append((fmt, random_decimal(rng, fmt)))
        elif r < 0.75:
            cases.append((fmt, long_decimal(rng, fmt)))
        elif r < 0.87:
            cases.append((fmt, random_hexfloat(rng, fmt)))
        else:
            cases.append((fmt, random_integer(rng)))
    return cases


# ---- C++ emission ------------------------------------------------------------------------------

CHECKER = os.path.join(HERE, "literal_check.cpp")


def is_integer_spelling(sp):
    low = sp.lower().replace("'", "")
    if low.startswith("0x"):
        return "." not in low and "p" not in low
    return not any(c in low for c in ".e")


def case_line(fmt, sp, ref):
    refl = hexlit(ref[0], ref[1], fmt)
    if is_integer_spelling(sp):
        plain = refl if exact_value(sp) >= 2 ** 64 else "static_cast<%s>(%sULL)" % (fmt, sp)
    else:
        plain = sp + ("f" if fmt == "float" else "")
    return "LC_%s(%s, %s, %s)" % (fmt.upper(), sp, refl, plain)


def compile_cases(cxx, cases_path, extra=()):
    cmd = ([cxx] + FLAGS + ERROR_LIMITS[cxx] + list(extra) +
           ['-DROTKIT_LITERAL_CASES="%s"' % cases_path, CHECKER])
    env = dict(os.environ, LC_ALL="C")
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return p.returncode, p.stdout + p.stderr


def failing_lines(output, path):
    """Lines of the case file that any diagnostic points at (error, or macro/instantiation note)."""
    pat = re.compile(re.escape(os.path.basename(path)) + r":(\d+):")
    return {int(m.group(1)) for m in pat.finditer(output)}


def run_checks(args):
    cases = generate(args.cases, args.seed)
    good, bad = [], []
    for fmt, sp in cases:
        ref = reference(sp, fmt)
        if isinstance(ref, str):
            bad.append((fmt, sp, ref))
        else:
            good.append((fmt, sp, ref))
    # Sanity check of the Python reference against Python's own correctly rounded float().
    for fmt, sp, ref in good:
        if fmt == "double" and not sp.lower().startswith(("0x", "0b")):
            if is_integer_spelling(sp) and sp.startswith("0"):
                continue  # octal
            want = float(Fraction(ref[0]) * Fraction(2) ** ref[1])
            if float(sp.replace("'", "")) != want:
                sys.exit("reference disagrees with Python float() for " + sp)

    work = args.keep or tempfile.mkdtemp(prefix="literal_check_")
    os.makedirs(work, exist_ok=True)
    chunk = 400
    files = []
    for i in range(0, len(good), chunk):
        path = os.path.join(work, "cases_%03d.inc" % (i // chunk))
        with open(path, "w") as f:
            for fmt, sp, ref in good[i:i + chunk]:
                f.write(case_line(fmt, sp, ref) + "\n")
        files.append((path, good[i:i + chunk]))
    # Out-of-range literals: one file each, must fail with the rotkit message.
    neg = []
    for j, (fmt, sp, why) in enumerate(bad):
        path = os.path.join(work, "range_%03d.inc" % j)
        with open(path, "w") as f:
            f.write("LC_EVAL_%s(%s)\n" % (fmt.upper(), sp))
        neg.append((path, fmt, sp, why))

    jobs = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
        for cxx in COMPILERS:
            for path, group in files:
                jobs.append(("pos", cxx, path, group, ex.submit(compile_cases, cxx, path)))
            for path, fmt, sp, why in neg:
                jobs.append(("neg", cxx, path, (fmt, sp, why), ex.submit(compile_cases, cxx, path)))
        ok = True
        for cxx in COMPILERS:
            passed = failed = npass = nfail = 0
            for kind, c, path, info, fut in jobs:
                if c != cxx:
                    continue
                rc, out = fut.result()
                if kind == "pos":
                    lines = failing_lines(out, path)
                    if rc != 0 and not lines:
                        print("%s: %s failed to compile:\n%s" % (cxx, path, out[:3000]))
                        lines = set(range(1, len(info) + 1))
                    failed += len(lines)
                    passed += len(info) - len(lines)
                    for ln in sorted(lines)[:20]:
                        fmt, sp, ref = info[ln - 1]
                        print("%s FAIL %s %s (want %s)" % (cxx, fmt, sp, hexlit(ref[0], ref[1], fmt)))
                else:
                    fmt, sp, why = info
                    msg = "rotkit: angle literal is out of range for the type: too " + \
                          ("large" if why == "overflow" else "small")
                    if rc != 0 and msg in out:
                        npass += 1
                    else:
                        nfail += 1
                        print("%s FAIL (expected %s error) %s %s:\n%s" % (cxx, why, fmt, sp, out[:2000]))
            print("%-11s in-range literals: %d passed, %d failed; out-of-range literals rejected "
                  "with the rotkit message: %d passed, %d failed"
                  % (cxx, passed, failed, npass, nfail))
            ok = ok and failed == 0 and nfail == 0
    nd = sum(1 for c in good if c[0] == "double")
    print("cases: %d in range (%d double, %d float), %d out of range; files in %s"
          % (len(good), nd, len(good) - nd, len(bad), work))
    return 0 if ok else 1


# ---- constexpr cost ----------------------------------------------------------------------------

def cost_cases():
    mid = (Fraction(2 ** 52 + 1) + Fraction(1, 2)) * Fraction(2) ** -1074  # a 767-ish digit midpoint
    d, e = exact_decimal(mid)
    longest = d + "0" * 40 + "1"
    return [
        ("double", "1e-300"),
        ("double", "1.797693134862315708145274237317043567981e308"),
        ("double", "3.141592653589793238462643383279502884197"),
        ("double", "2.225073858507201136057409796709131975934e-308"),
        ("double", spell_decimal(random.Random(0), d, e, "sci")),
        ("double", spell_decimal(random.Random(0), longest, e - 41, "sci")),  # > 800 digits
        ("double", "3" + "9" * 1199 + "e-1523"),  # 1200 digits near 4e-324: divisor 5^1124
        ("float", "1.401298464324817070923729583289916131280e-45"),
    ]


def min_limit(cxx, path, flag, hi):
    rc, out = compile_cases(cxx, path, ["%s=%d" % (flag, hi)])
    if rc != 0:
        return None
    lo = 1
    while lo < hi:
        mid = (lo + hi) // 2
        rc, _ = compile_cases(cxx, path, ["%s=%d" % (flag, mid)])
        if rc == 0:
            hi = mid
        else:
            lo = mid + 1
    return lo


def run_cost(args):
    work = tempfile.mkdtemp(prefix="literal_cost_")
    print("smallest limit that still compiles (defaults: clang -fconstexpr-steps=1048576, "
          "gcc -fconstexpr-ops-limit=33554432)")
    for k, (fmt, sp) in enumerate(cost_cases()):
        path = os.path.join(work, "cost_%d.inc" % k)
        with open(path, "w") as f:
            f.write("LC_EVAL_%s(%s)\n" % (fmt.upper(), sp))
        c = min_limit("clang++-19", path, "-fconstexpr-steps", 1048576)
        g = min_limit("g++", path, "-fconstexpr-ops-limit", 33554432)
        ndig = sum(ch.isdigit() for ch in sp.split("e")[0])
        label = sp if len(sp) <= 50 else sp[:24] + "...(%d digits)...%s" % (ndig, sp[-8:])
        print("  %-6s %-62s clang steps %8s   gcc ops %8s" % (fmt, label, c, g))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", type=int, default=6000)
    ap.add_argument("--seed", type=int, default=20240601)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--keep", help="directory for the generated files (default: a temp dir)")
    ap.add_argument("--cost", action="store_true", help="measure constexpr cost of worst cases")
    args = ap.parse_args()
    return run_cost(args) if args.cost else run_checks(args)


if __name__ == "__main__":
    sys.exit(main())
