"""Load the paper's claims (``claims.toml``) and compute each one's status with its check."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from symclosure.errors import InputError
from symclosure.files import read_text, read_toml_tables

__all__ = ["CLAIMS_FILE", "Claim", "Row", "SEED", "load_claims", "read_seed", "run_audit", "run_claim"]

#: The claims of the paper audit, as data.
CLAIMS_FILE = Path(__file__).resolve().with_name("claims.toml")
#: The seed text (the paper as text), next to the repository: ``../shared/seed/``.
SEED = Path(__file__).resolve().parents[3] / "shared" / "seed" / "krut2010-form-closure-underactuated-hands.txt"
_REQUIRED = ("id", "where", "quote", "computes", "command", "check")


@dataclass(frozen=True)
class Claim:
    """One claim: the quote, where it is, what symclosure computes, the command, and the check with its parameters."""

    id: str
    where: str
    quote: str
    computes: str
    command: str
    check: str
    params: tuple

    def __getitem__(self, key):
        if key == "id":
            return self.id
        return dict(self.params)[key]

    def __contains__(self, key) -> bool:
        return key in dict(self.params)

    def get(self, key, default=None):
        return dict(self.params).get(key, default)


@dataclass(frozen=True)
class Row:
    """A claim and its computed status, with what the check observed."""

    claim: Claim
    status: str
    observed: str
    quote: str


def load_claims(path=None) -> tuple[Claim, ...]:
    """Read and validate the claims file; one line naming the file, the claim and the field on error."""
    from symclosure.paper.checks import CHECKS

    path = Path(path) if path is not None else CLAIMS_FILE
    raw = read_toml_tables(path, "claim")
    out, seen = [], set()
    for i, c in enumerate(raw, 1):
        where = f"{path}: claim #{i}" + (f" ({c['id']!r})" if isinstance(c, dict) and isinstance(c.get("id"), str) else "")
        if not isinstance(c, dict):
            raise InputError(f"{where}: expected a table")
        for key in _REQUIRED:
            if not isinstance(c.get(key), str):
                raise InputError(f"{where}, field {key!r}: expected a string")
        if c["check"] not in CHECKS:
            raise InputError(f"{where}, field 'check': expected one of {sorted(CHECKS)}, got {c['check']!r}")
        if c["id"] in seen:
            raise InputError(f"{where}, field 'id': {c['id']!r} is used twice")
        seen.add(c["id"])
        params = tuple((k, v) for k, v in c.items() if k not in _REQUIRED)
        out.append(Claim(**{k: c[k] for k in _REQUIRED}, params=params))
    return tuple(out)


def read_seed(path=None) -> str | None:
    """The seed text; without ``path``, None when :data:`SEED` is not there (the claims that need
    it say so). A ``path`` given (``--seed FILE``) must be readable: anything else is refused.

    >>> read_seed("/nonexistent/seed.txt")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: /nonexistent/seed.txt: no such file; expected the seed paper as text
    """
    if path is None:
        if not SEED.is_file():
            return None
        path = SEED
    text = read_text(path, "the seed paper as text")
    if not text.strip():
        raise InputError(f"{path}: the file is empty; expected the seed paper as text")
    return text


def run_claim(claim: Claim, ctx) -> Row:
    """Compute one claim's status."""
    from symclosure.paper.checks import CHECKS

    status, observed = CHECKS[claim.check](claim, ctx)
    quote = claim.quote
    if not quote and claim.check == "catalogue_claim":  # the quote lives with the catalogue's claim
        from symclosure.paper.checks import catalogue_quote

        quote = catalogue_quote(ctx, claim["claim"])
    return Row(claim, status, observed, quote)


def run_audit(claims=None, seed=None, only=None) -> list[Row]:
    """Every claim's row (``only``: the claims with these ids)."""
    from symclosure.paper.checks import Context

    claims = load_claims() if claims is None else claims
    if only:
        unknown = sorted(set(only) - {c.id for c in claims})
        if unknown:
            raise InputError(f"--only: no claim {unknown[0]!r}; see symclosure/paper/claims.toml")
        claims = [c for c in claims if c.id in set(only)]
    ctx = Context(seed=read_seed(seed))
    return [run_claim(c, ctx) for c in claims]
