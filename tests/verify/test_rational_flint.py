"""The rational checker on FLINT (issue 15): the fast reader reads what the general one reads, the ranks
are exact where the modular lower bounds fail, the size limit is named, and large reports are checked."""

import random
import sys
from decimal import Decimal
from fractions import Fraction

import flint
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import symclosure.verify.rational as rational
from symclosure.verify.rational import check_report

_PRIMES = rational._PRIMES  # tests of this module may read its private names
P = _PRIMES[0] * _PRIMES[1]  # a multiple of both moduli: every modular rank of a multiple of P is 0


def _read(x):
    """('ok', Fraction) or ('refused', message), through the fast reader."""
    try:
        return "ok", Fraction(*rational._ratio(x, "x"))
    except rational._Fail as exc:
        return "refused", str(exc)


def _general(x):
    """The same through the general reader (regex, then Fraction), which the fast one must agree with."""
    try:
        return "ok", rational._number(x, "x")
    except rational._Fail as exc:
        return "refused", str(exc)


TRICKY = ["3", "-7/2", " -6/4 ", " -6 / 4 ", "-6 /4", "-6/ 4", "-6/\u00a04", "+3/4", "3/+4", "3/-4", "-3/-4", "3/0", "-0/5", "0/0", "007/010", "1_0", "1/1_0",
          "٣/٤", "\u00a03\u2003", "3\x00", "0.5", ".5", "1e3", "1E-3", "1e3/2", "1.5/2", "", " ", "/", "3/", "/4",
          "--3", "+-3", "- 3", "3 4", "3/4/5", "0x10", "²", "+", "-", "1/ 2", "1 /2", "\t-12\n"]


@pytest.mark.parametrize("x", TRICKY)
def test_the_fast_reader_agrees_with_the_general_one(x):
    assert _read(x) == _general(x)


@given(st.text(alphabet="0123456789+-/ ._eE٣\u00a0", max_size=12))
@settings(max_examples=400, deadline=None)
def test_the_fast_reader_agrees_on_any_short_string(x):
    assert _read(x) == _general(x)


@pytest.mark.parametrize("digits", [999, 1000, 1001, 4000, 4301, 20_000])
@pytest.mark.parametrize("form, value", [
    ("{a}", lambda a, b: a), ("-{a}", lambda a, b: -a), (" +{a} ", lambda a, b: a), ("{a}/3", lambda a, b: Fraction(a, 3)),
    ("-1/{a}", lambda a, b: Fraction(-1, a)), ("{a}/{b}", lambda a, b: Fraction(a, b))])
def test_long_integers_are_read_exactly(digits, form, value):
    # past 1000 digits FLINT reads the digits; past 4300, CPython's int(str) would refuse them
    a, b = 7 * (10**digits - 1) // 9, 10 ** (digits - 1) + 3  # "77...7" and "10...03", built without parsing
    x = form.format(a="7" * digits, b="1" + "0" * (digits - 2) + "3")
    assert _read(x) == ("ok", value(a, b))


def test_a_long_string_of_other_digits_goes_to_the_general_reader():
    x = "٣" * 1200  # Arabic-Indic digits: Python reads them, FLINT does not; the general reader decides
    assert _read(x) == _general(x) == ("ok", Fraction(int(x)))


def test_every_kind_of_entry_gives_the_same_integers():
    M = [[Fraction(1, 2), 3, "-5/4", Decimal("0.25")]]
    assert rational._integer_matrix(M) == ([[2, 12, -5, 1]], [4])


# --- ranks: modular lower bounds, and FLINT's exact rank where they fail ----------------------------------------

EQ41 = [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]
SLAB = [[1, 0, 0], [0, 1, -1], [0, -1, 1]]  # x >= 0, y = z: ker M = span (0, 1, 1), the ray (1, 0, 0)


def _m(rows, scale=1):
    return [[str(scale * x) for x in row] for row in rows]


def _form_closed(weights, basis):
    return {"verdict": "form-closed", "certificate": {"motion": None, "weights": weights, "basis_rows": basis},
            "equality_rows": list(range(len(weights))), "free_cone": None, "path": "rational"}


def _undetermined(motion, weights, eq, lineality, rays):
    return {"verdict": "undetermined", "certificate": {"motion": motion, "weights": weights, "basis_rows": None},
            "equality_rows": eq, "free_cone": {"lineality": lineality, "rays": rays}, "path": "rational"}


def test_the_moduli_are_primes():
    assert all(flint.fmpz(p).is_prime() for p in _PRIMES)


def test_multiples_of_every_modulus_are_decided_by_the_exact_rank():
    assert check_report(_m(EQ41, P), _form_closed(["1", "1", "1", "1"], [0, 1, 2])).ok
    report = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", str(P), str(P)]], [["1", "0", "0"]])
    assert check_report(_m(SLAB, P), report).ok
    singular = [[3, -7, 11], [-5, 2, 13], [-20, -21, 146], [22, 26, -170]]  # row 2 = 5 r0 + 7 r1
    result = check_report(_m(singular, P), _form_closed(["1", "1", "1", "1"], [0, 1, 2]))
    assert result.problems == ("the basis_rows submatrix is singular",)


@pytest.mark.parametrize("k, expected", [(0, True), (1, True), (2, True), (3, False)])
def test_rank_at_least_is_exact_at_the_boundary(k, expected):
    Z = flint.fmpz_mat([[P, 0, P], [0, P, P], [P, P, 2 * P]])  # rank 2 over Q, rank 0 modulo either prime
    assert rational._rank_at_least(Z, k) is expected


def test_rank_at_least_on_an_empty_matrix():
    assert rational._rank_at_least(flint.fmpz_mat(0, 3), 0)
    assert not rational._rank_at_least(flint.fmpz_mat(0, 3), 1)


def test_a_rational_column_of_weights_times_m_is_shown_exactly():
    M = [["1/2", "1"], ["-1/3", "0"], ["0", "-1"]]
    report = _form_closed(["1", "1", "1"], [0, 1])
    assert check_report(M, report).problems == ("weights^T M is not zero (column 0: 1/6)",)
    report["certificate"]["weights"] = ["2", "3", "2"]
    assert check_report(M, report).ok


# --- the size limit on cleared denominators ----------------------------------------------------------------------


def _coprime_row(g):
    """g entries 1/p for the first g odd primes: their lcm is the product (about 37 bits for g = 10)."""
    primes = [3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41][:g]
    return [f"1/{q}" for q in primes]


def _motion_report(g):
    return {"verdict": "not-form-closed", "certificate": {"motion": ["1"] * g, "weights": None, "basis_rows": None},
            "equality_rows": [], "free_cone": None, "path": "rational"}


def test_a_matrix_whose_cleared_rows_exceed_the_limit_is_refused(monkeypatch):
    M = [_coprime_row(10), ["1"] * 10]  # row 0: a common denominator of 37 bits, 370 bits once cleared
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 369)
    assert check_report(M, _motion_report(10)).problems == (
        "M[0]: a common denominator of 37 bits for 10 entries, beyond the verifier's limit MAX_CLEARED_BITS = 369 "
        "(entries x bits of their common denominator)",)
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 380)  # 370 + 10 x 1 bit for the integer row
    assert check_report(M, _motion_report(10)).ok


def test_the_limit_counts_all_rows_of_the_matrix(monkeypatch):
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 600)
    M = [_coprime_row(10), _coprime_row(10)]
    assert check_report(M[:1], _motion_report(10)).ok  # one row alone is within the limit, two are not
    problem = check_report(M, _motion_report(10)).problems[0]
    # row 1's partial lcms have 2, 4, 7, 11, 14, 18, 23, 27 bits: 370 + 10 x 23 = 600 is the limit, 27 is beyond
    assert problem == ("M[1]: a common denominator of 27 bits for 10 entries, after 370 bits for the rows before, "
                       "beyond the verifier's limit MAX_CLEARED_BITS = 600 (entries x bits of their common denominator)")


@pytest.mark.parametrize("field", ["motion", "weights"])
def test_a_certificate_vector_whose_cleared_entries_exceed_the_limit_is_refused(monkeypatch, field):
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 100)
    if field == "motion":  # denominators 10^20 + 39 and 10^21 + 117 (both prime): 137 bits, twice
        report = _motion_report(2)
        report["certificate"]["motion"] = [f"1/{10**20 + 39}", f"1/{10**21 + 117}"]
        M = [["1", "0"], ["0", "1"], ["1", "1"]]
    else:  # denominators 1000003, 1000033, 1000037 (primes): 60 bits, three times
        report = _form_closed(["1/1000003", "1/1000033", "1/1000037"], [0, 1])
        M = [["1", "0"], ["0", "1"], ["-1", "-1"]]
    problem = check_report(M, report).problems[0]
    assert problem.startswith(f"{field}: a common denominator of ") and "MAX_CLEARED_BITS = 100" in problem
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 1 << 28)
    assert check_report(M, report).ok is (field == "motion")  # these weights are not a zero combination


# --- larger reports, with 12-digit decimal entries (as measured data gives) -------------------------------------


@pytest.mark.parametrize("seed", [1, 2])
def test_a_form_closed_report_with_decimal_entries_is_checked_and_forgeries_refused(seed):
    rng = random.Random(seed)
    g, n = 12, 20
    rows = [[Fraction(rng.randint(-9 * 10**12, 9 * 10**12), 10**12) for _ in range(g)] for _ in range(n - 1)]
    lam = [rng.randint(1, 9) for _ in range(n - 1)]
    rows.append([-sum(l * r[j] for l, r in zip(lam, rows)) for j in range(g)])  # weights (lam, 1)
    M = [[str(x) for x in r] for r in rows]
    weights = [str(x) for x in lam] + ["1"]
    basis = list(range(g))
    assert check_report(M, _form_closed(weights, basis)).ok
    forged = list(weights)
    forged[3] = str(lam[3] + 1)
    assert check_report(M, _form_closed(forged, basis)).problems[0].startswith("weights^T M is not zero (column ")
    # a basis with a repeated row's combination is singular
    rows2 = [list(r) for r in rows]
    rows2[1] = [2 * a - 3 * b for a, b in zip(rows[0], rows[2])]
    rows2[-1] = [-sum(l * r[j] for l, r in zip(lam, rows2[:-1])) for j in range(g)]
    M2 = [[str(x) for x in r] for r in rows2]
    assert check_report(M2, _form_closed(weights, basis)).problems == ("the basis_rows submatrix is singular",)


# --- the free cone: non-list fields, and the size limit names the vector -------------------------------------------


@pytest.mark.parametrize("key, value", [("rays", "x"), ("rays", {"a": 1}), ("lineality", 5), ("lineality", {"a": 1})])
def test_a_free_cone_field_that_is_not_a_list_is_refused(key, value):
    report = _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "1", "1"]], [["1", "0", "0"]])
    report["free_cone"][key] = value
    assert check_report(_m(SLAB), report).problems == (f"free_cone.{key} must be a list of vectors",)


@pytest.mark.parametrize("key", ["lineality", "rays"])
def test_the_size_limit_names_the_free_cone_vector(monkeypatch, key):
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 100)
    lin, rays = [["0", "1", "1"]], [["1", "0", "0"]]
    big = ["0", f"1/{10**20 + 39}", f"1/{10**21 + 117}"] if key == "lineality" else [f"1/{10**20 + 39}", "0", "0"]
    if key == "lineality":
        lin = [big]
    else:
        rays = [rays[0], ["2", "0", "0"], [big[0], f"1/{10**21 + 117}", f"-1/{10**21 + 117}"]]
    problem = check_report(_m(SLAB), _undetermined(["1", "0", "0"], ["0", "1", "1"], [1, 2], lin, rays)).problems[0]
    assert problem.startswith(f"{key}[{0 if key == 'lineality' else 2}]: a common denominator of ")


# --- the size limit at its boundary, for a vector, for the weights and over three rows -----------------------------
# kills x__clear__mutmut_1, x__lcm__mutmut_1 (one bit counted before any) and x__integer_matrix__mutmut_16 (only the
# last row counted).


def test_a_motion_at_the_size_limit_is_checked_and_one_bit_beyond_refused(monkeypatch):
    M, report = [["1", "0"], ["0", "1"], ["1", "1"]], _motion_report(2)
    report["certificate"]["motion"] = ["1/3", "1/5"]  # a common denominator of 15: 4 bits, twice
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 8)
    assert check_report(M, report).ok
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 7)
    assert check_report(M, report).problems[0].startswith("motion: a common denominator of 4 bits for 2 entries")


def test_weights_at_the_size_limit_are_checked_and_one_bit_beyond_refused(monkeypatch):
    M, report = [["1", "0"], ["0", "1"], ["-1", "-1"]], _form_closed(["1/3", "1/3", "1/3"], [0, 1])
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 6)  # a common denominator of 3: 2 bits, three times
    assert check_report(M, report).ok
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 5)
    assert check_report(M, report).problems[0].startswith("weights: a common denominator of 2 bits for 3 entries")


def test_the_limit_adds_up_every_row_before(monkeypatch):
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 1000)  # 370 bits a row: two rows fit, three do not
    assert check_report([_coprime_row(10)] * 2, _motion_report(10)).ok
    problem = check_report([_coprime_row(10)] * 3, _motion_report(10)).problems[0]
    assert problem.startswith("M[2]: a common denominator of") and "after 740 bits for the rows before" in problem


# --- what the fast reader leaves to the general one: long decimals, int subclasses; and the last-resort result -----
# kills x__number__mutmut_29, 31, 34-38 (the long-entry branch, now reached only by entries the fast reader does not
# take), x_check_report__mutmut_275, 279, 280 (the motion of an undetermined report named) and 339 (ok = None).


def test_a_long_decimal_entry_is_read_exactly_and_the_int_limit_restored():
    from symclosure.verify.inputs import MAX_ENTRY_CHARS

    limit = sys.get_int_max_str_digits()
    M, report = [["1", "0"], ["0", "1"], ["1", "1"]], _motion_report(2)
    for x in ("0." + "0" * 5000 + "3", "3." + "0" * (MAX_ENTRY_CHARS - 2)):  # 5,003 and MAX_ENTRY_CHARS characters
        report["certificate"]["motion"] = [x, "1"]
        assert check_report(M, report) == rational.CheckResult(True, (), ("M motion > 0 in every row (eq. 36)",))
        assert sys.get_int_max_str_digits() == limit
    report["certificate"]["motion"] = ["3." + "0" * (MAX_ENTRY_CHARS - 1), "1"]
    assert check_report(M, report).problems == (
        f"motion[0]: an entry of {MAX_ENTRY_CHARS + 1:,} characters, beyond the verifier's limit "
        f"MAX_ENTRY_CHARS = {MAX_ENTRY_CHARS:,}",)


class _Int(int):
    """An int subclass (an IntEnum member, say): not an int by type, so the general reader takes it."""


def test_an_int_subclass_entry_is_read_as_its_value():
    M = [[_Int(1), _Int(0)], [_Int(0), _Int(1)], [_Int(1), _Int(1)]]
    assert check_report(M, _motion_report(2)).ok is True


def test_the_motion_of_an_undetermined_report_is_named_at_the_size_limit(monkeypatch):
    monkeypatch.setattr(rational, "MAX_CLEARED_BITS", 100)
    report = _undetermined([f"1/{10**20 + 39}", "0", "0"], ["0", "1", "1"], [1, 2], [["0", "1", "1"]], [["1", "0", "0"]])
    assert check_report(_m(SLAB), report).problems[0].startswith("motion: a common denominator of 67 bits for 3 entries")


def test_a_malformed_matrix_gets_the_last_resort_result():
    result = check_report([1, 2], _motion_report(2))
    assert result == rational.CheckResult(False, ("malformed report (TypeError: \"'int' object is not iterable\")",), ())


def test_weights_with_huge_unrelated_denominators_are_refused_quickly():
    """The common denominator is built in FLINT (GMP's subquadratic gcd): 60 weights 1/(10**30000 + 2k + 1) are
    refused by MAX_CLEARED_BITS (Python's quadratic gcd took minutes on the adversary's 99,000-digit version)."""
    n = 60
    weights = [f"1/1{str(2 * k + 1).zfill(30000)}" for k in range(n)]  # 1/(10**30000 + 2k + 1), as text
    report = {"verdict": "form-closed", "order": 1, "g": 1, "constraints": n, "columns": ["u"],
              "rows": [f"r{i}" for i in range(n)], "certificate": {"motion": None, "weights": weights,
                                                                  "basis_rows": [0]},
              "equality_rows": list(range(n)), "free_cone": None, "path": "rational", "method": "x"}
    M = [[1] if i % 2 == 0 else [-1] for i in range(n)]
    from symclosure.verify.rational import MAX_CLEARED_BITS, check_report

    res = check_report(M, report)
    assert not res.ok
    assert "weights: a common denominator of" in res.problems[0]
    assert f"MAX_CLEARED_BITS = {MAX_CLEARED_BITS:,}" in res.problems[0]


def test_equality_rows_listed_twice_are_refused():
    """As the irrational checker does: a list with a repeated row is not the set it claims to be (adversary)."""
    from symclosure.verify.rational import check_report

    M = [[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]]
    report = {"verdict": "form-closed", "order": 1, "g": 3, "constraints": 4, "columns": ["u_x", "x_1", "x_2"],
              "rows": ["a", "b", "c", "d"], "certificate": {"motion": None, "weights": ["1", "1", "1", "1"],
                                                            "basis_rows": [0, 1, 2]},
              "equality_rows": [0, 1, 2, 3], "free_cone": None, "path": "rational", "method": "x"}
    assert check_report(M, report).ok
    res = check_report(M, {**report, "equality_rows": [0, 1, 2, 3, 3]})
    assert not res.ok and res.problems == ("equality_rows lists a row twice",)
