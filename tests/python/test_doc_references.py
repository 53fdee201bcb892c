"""Every reference to a document or a path in the repository resolves inside the repository.

A user who clones floatdock gets only the repository, so a comment, docstring, test, doc, CLI
string or data file that cites a document must cite one that is in it. The scanner reads the
text files of the repository (:data:`SCAN_DIRS`, :data:`SCAN_FILES`) and reports, as
``file:line: reference: problem``:

- a **document reference** — a token ending in ``.md`` (``docs/physics.md``, ``README.md``, a
  Markdown link target ``(simulation.md#events)``), optionally followed by ``§N`` (or a list
  ``§N, §M``), by a quoted section title (``, "Errors"`` or ``"Errors"``) or by ``#anchor`` —
  whose document does not exist (resolved against the repository root, ``docs/`` and the citing
  file's directory, as Markdown links and plain mentions are read), whose ``§N`` has no heading
  starting with ``§N`` in that document, or whose title or anchor matches no heading (titles
  case-insensitively, a leading ``§N`` of the heading optional; anchors as GitHub makes them
  from the headings). The parts of a reference may be split over lines by comment leaders
  (``//``, ``///``, ``#``, ``*``). Tokens inside URLs and wildcards (``*.md``) are not
  references;
- a **path outside the repository**: a relative path that climbs out of the repository from the
  citing file's directory (``../../x`` too high), the brief's sibling folders (``../shared/``,
  ``../seeds/``), an absolute path under ``/work/``, ``/home/``, ``/root/``, ``/Users/``,
  ``/mnt/``, ``/srv/`` (a build machine's), and a ``/tmp/`` path that names a build tree or an
  environment (``/tmp/…build…/``, ``/tmp/…venv…/``, ``…/bin/python``, ``site-packages``).
  Runtime scratch paths (``/tmp/baseline`` as a command-line example, ``tmp_path``, ``/dev/null``)
  and system paths (``/usr/include``) are not references and are allowed;
- in Markdown files (``docs/``, ``README.md``), a repository path in backticks or a link that
  starts with a top-level directory (``tests/validation/test_beam.py``) and does not exist.

Pure Python; no floatdock import.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

#: Directories scanned, relative to the repository root.
SCAN_DIRS = ("cpp", "python", "tests", "scripts", "benchmarks", "examples", "data", "docs",
             "cmake", ".ci")
#: Single files scanned at the root.
SCAN_FILES = ("README.md", "CMakeLists.txt", "pyproject.toml", ".clang-format", ".gitignore")
#: Text files by suffix; files without a suffix (scripts/quickstart, .ci/run) are read too.
TEXT_SUFFIXES = {".py", ".pyi", ".cpp", ".hpp", ".h", ".md", ".toml", ".txt", ".cmake", ".cfg",
                 ".ini", ".yml", ".yaml", ".sh", ".json", ".inp"}
#: Directories never scanned (build products, environments, caches).
SKIP_DIRS = {".git", "build", "_skbuild", "dist", ".venv", "venv", "__pycache__",
             ".pytest_cache", ".ruff_cache", "out", "floatdock-out", "node_modules"}
#: This file: its docstring and self-tests hold deliberately broken references.
SELF = Path(__file__).resolve()

# ---- the grammar of a reference ----------------------------------------------------------

#: What may separate the parts of a reference: spaces, or a line break with a comment leader.
GAP = r"[ \t]*(?:\n[ \t]*(?:///?|#+|\*|--|;)?[ \t]*)?"
#: A document path: a token ending in .md (not inside a longer token).
DOC = re.compile(r"(?<![\w./\\-])(?P<path>(?:\.{1,2}/|/)?(?:[\w.-]+/)*[\w-]+\.md)(?![\w-])")
ANCHOR = re.compile(r"#(?P<anchor>[\w-]+)")
SECTION = re.compile(r"`?" + GAP + r"§[ \t]?(?P<n>\d+)(?!\.\d)")
MORE_SECTIONS = re.compile(GAP + r"(?:,|and|or|&|–)" + GAP + r"§[ \t]?(?P<n>\d+)(?!\.\d)")
#: A quoted title; it may itself be broken over lines by comment leaders.
TITLE_TEXT = r"\"(?P<title>[A-Za-z§](?:[^\"\n]|\n[ \t]*(?:///?|#+|\*|--|;)?[ \t]*){0,79})\""
TITLE = re.compile(r"`?(?:," + GAP + r"|[ \t]+)" + TITLE_TEXT)
MORE_TITLES = re.compile(GAP + r"(?:and|,)" + GAP + TITLE_TEXT)
LEADERS = re.compile(r"\s*\n\s*(?:///?|#+|\*|--|;)?\s*")
URL = re.compile(r"[a-z][a-z0-9+.-]*://[^\s)>\]\"'`]+", re.I)

#: Paths outside the repository.
SIBLING = re.compile(r"(?<![\w.-])(?:\.\./)+(?:shared|seeds|design)/[\w./-]*")
ABSOLUTE = re.compile(r"(?<![\w.:/~\\-])/(?:work|home|root|Users|mnt|srv)/[\w./+-]*")
TMP_BUILD = re.compile(
    r"(?<![\w.:/~\\-])/tmp/[\w./+-]*(?:build|venv|site-packages|bin/python)[\w./+-]*"
)
RELATIVE = re.compile(r"(?<![\w./\\-])(?:\.\./)+[\w.-][\w./-]*")
#: Repository paths named in Markdown: in backticks or as a link target.
TOP = r"(?:cpp|python|tests|scripts|benchmarks|examples|data|docs|cmake)"
MD_PATH = re.compile(r"(?:`|\]\()(?P<path>" + TOP + r"/[\w./-]*?)(?:#[\w-]*)?(?:`|\))")


@dataclass(frozen=True)
class Finding:
    """One unresolved reference."""

    file: str  #: relative to the repository root
    line: int
    reference: str
    problem: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}: {self.reference!r}: {self.problem}"


# ---- documents and their headings --------------------------------------------------------


def _strip_fenced_code(text: str) -> str:
    """Markdown without its fenced code blocks (their '#' lines are not headings)."""
    return re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)


def _heading_text(raw: str) -> str:
    text = raw.strip().rstrip("#").strip()
    return re.sub(r"[`*]", "", text)


def _normalise(title: str) -> str:
    return re.sub(r"\s+", " ", re.sub(r"[`*]", "", title)).strip().lower()


def github_slug(heading: str) -> str:
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces → '-'."""
    text = heading.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


@dataclass(frozen=True)
class Headings:
    """The headings of one Markdown document."""

    titles: frozenset[str]  #: normalised heading texts, with and without a leading §N
    sections: frozenset[str]  #: N of every heading starting with §N
    anchors: frozenset[str]  #: GitHub anchors


def headings_of(text: str) -> Headings:
    """Titles, § numbers and anchors of the headings of a Markdown text."""
    titles, sections, anchors = set(), set(), set()
    seen: dict[str, int] = {}
    for match in re.finditer(r"^#{1,6}[ \t]+(.+)$", _strip_fenced_code(text), re.M):
        heading = _heading_text(match.group(1))
        titles.add(_normalise(heading))
        numbered = re.match(r"§[ \t]?(\d+)(?!\d)[ \t.:—–-]*(.*)$", heading)
        if numbered:
            sections.add(numbered.group(1))
            titles.add(_normalise(numbered.group(2)))
        slug = github_slug(heading)
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        anchors.add(slug if count == 0 else f"{slug}-{count}")
    return Headings(frozenset(titles), frozenset(sections), frozenset(anchors))


@cache
def _headings_of_file(path: Path) -> Headings:
    return headings_of(path.read_text(encoding="utf-8", errors="replace"))


def resolve_document(reference: str, citing: Path, root: Path = ROOT) -> Path | None:
    """The repository file a document reference names, or None (absolute or missing)."""
    if reference.startswith("/"):
        return None
    for base in (root, root / "docs", citing.parent):
        candidate = Path(os.path.normpath(base / reference))
        if candidate.is_relative_to(root) and candidate.is_file():
            return candidate
    return None


# ---- the scanner -------------------------------------------------------------------------


def _line_of(text: str, index: int) -> int:
    return text.count("\n", 0, index) + 1


def _in_spans(index: int, spans: list[tuple[int, int]]) -> bool:
    return any(start <= index < end for start, end in spans)


def scan_text(text: str, citing: Path, root: Path = ROOT) -> list[Finding]:
    """The unresolved references of one file's text (`citing`: where the file is)."""
    relative = citing.relative_to(root).as_posix() if citing.is_relative_to(root) else str(citing)
    findings: list[Finding] = []
    urls = [m.span() for m in URL.finditer(text)]

    def report(index: int, reference: str, problem: str) -> None:
        findings.append(Finding(relative, _line_of(text, index), reference, problem))

    for match in DOC.finditer(text):
        if _in_spans(match.start(), urls):
            continue
        path = match.group("path")
        end = match.end()
        anchor = ANCHOR.match(text, end)
        sections: list[str] = []
        titles: list[str] = []
        if anchor:
            end = anchor.end()
        else:
            section = SECTION.match(text, end)
            if section:
                sections.append(section.group("n"))
                end = section.end()
                while more := MORE_SECTIONS.match(text, end):
                    sections.append(more.group("n"))
                    end = more.end()
            title = TITLE.match(text, end)
            if title:
                titles.append(title.group("title"))
                end = title.end()
                while more := MORE_TITLES.match(text, end):
                    titles.append(more.group("title"))
                    end = more.end()
        titles = [LEADERS.sub(" ", title) for title in titles]
        reference = LEADERS.sub(" ", text[match.start():end])
        document = resolve_document(path, citing, root)
        if document is None:
            report(match.start(), reference, "no such document in the repository")
            continue
        if not (sections or titles or anchor):
            continue
        headings = _headings_of_file(document)
        for n in sections:
            if n not in headings.sections:
                report(match.start(), reference, f"{path} has no heading §{n}")
        for title in titles:
            if _normalise(title) not in headings.titles:
                report(match.start(), reference, f"{path} has no heading {title!r}")
        if anchor and anchor.group("anchor") not in headings.anchors:
            report(match.start(), reference, f"{path} has no heading #{anchor.group('anchor')}")

    for pattern, problem in (
        (SIBLING, "a path outside the repository (the design brief's folders)"),
        (ABSOLUTE, "an absolute path outside the repository"),
        (TMP_BUILD, "a build machine's path (a build tree or environment under /tmp)"),
    ):
        for match in pattern.finditer(text):
            if not _in_spans(match.start(), urls):
                report(match.start(), match.group(0), problem)
    for match in RELATIVE.finditer(text):
        if _in_spans(match.start(), urls) or SIBLING.match(text, match.start()):
            continue
        target = Path(os.path.normpath(citing.parent / match.group(0)))
        if not target.is_relative_to(root):
            report(match.start(), match.group(0), "a relative path that leaves the repository")

    if citing.suffix == ".md":
        for match in MD_PATH.finditer(text):
            path = match.group("path").rstrip(".")
            if any(c in path for c in "<>*{}…") or _in_spans(match.start(), urls):
                continue
            if not (root / path).exists():
                report(match.start(), path, "no such path in the repository")
    return findings


def repository_files(root: Path = ROOT) -> list[Path]:
    """The text files the scanner reads."""
    files = [root / name for name in SCAN_FILES if (root / name).is_file()]
    for directory in SCAN_DIRS:
        for dirpath, dirnames, filenames in os.walk(root / directory):
            dirnames[:] = sorted(d for d in dirnames
                                 if d not in SKIP_DIRS and not d.endswith(".egg-info"))
            for name in sorted(filenames):
                path = Path(dirpath) / name
                if path.suffix in TEXT_SUFFIXES or (path.suffix == "" and not name.startswith(".")):
                    files.append(path)
    return [f for f in files if f.resolve() != SELF and f.stat().st_size < 2_000_000]


def scan_repository(root: Path = ROOT) -> list[Finding]:
    """Every unresolved reference in the repository."""
    findings: list[Finding] = []
    for path in repository_files(root):
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # not a text file
        findings += scan_text(text, path, root)
    return findings


@pytest.fixture(scope="module")
def findings() -> list[Finding]:
    return scan_repository()


def test_references_resolve_inside_the_repository(findings: list[Finding]) -> None:
    assert not findings, "unresolved references:\n" + "\n".join(map(str, findings))


def test_the_scan_covers_the_repository() -> None:
    scanned = {p.relative_to(ROOT).as_posix() for p in repository_files()}
    for expected in ("README.md", "docs/physics.md", "python/floatdock/cli.py",
                     "cpp/include/floatdock/hydrostatics/tank.hpp", "data/docks/fd150.toml",
                     "scripts/generate_api_docs.py", "CMakeLists.txt", "pyproject.toml"):
        assert expected in scanned, expected


# ---- the scanner on synthetic text -------------------------------------------------------


@pytest.fixture
def tree(tmp_path: Path) -> Path:
    """A small repository: docs/guide.md with numbered and titled headings, and code/."""
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "guide.md").write_text(
        "# Guide\n\n## §1 Hydrostatics (exact)\n\n### Tanks\n\n## §2 Errors and statuses\n\n"
        "```\n# §9 not a heading\n```\n"
    )
    (tmp_path / "code").mkdir()
    return tmp_path


def _scan(tree: Path, text: str, where: str = "code/a.py") -> list[str]:
    return [f.problem for f in scan_text(text, tree / where, tree)]


def test_scanner_accepts_good_references(tree: Path) -> None:
    good = (
        "# see docs/guide.md §1 and docs/guide.md §1, \"Tanks\"\n"
        "# (docs/guide.md §1, §2; docs/guide.md, \"Errors and statuses\")\n"
        "# guide.md §2 is found via docs/; docs/guide.md, \"Hydrostatics (exact)\"\n"
        "// a citation split over lines (docs/guide.md,\n// \"Tanks\") and docs/guide.md\n"
        "//   §2, and one split inside its title: (docs/guide.md, \"Errors\n// and statuses\").\n"
        "# https://example.org/MISSING.md and *.md and ../code/a.py and /tmp/baseline /dev/null\n"
    )
    assert _scan(tree, good) == []
    link = "[§1](guide.md#1-hydrostatics-exact), [tanks](guide.md#tanks), `docs/guide.md`"
    assert _scan(tree, link, "docs/other.md") == []


def test_scanner_rejects_bad_references(tree: Path) -> None:
    assert _scan(tree, "see MISSING.md") == ["no such document in the repository"]
    assert _scan(tree, "docs/guide.md §3") == ["docs/guide.md has no heading §3"]
    assert _scan(tree, "docs/guide.md §9") == ["docs/guide.md has no heading §9"]  # in code
    assert _scan(tree, 'docs/guide.md, "Nowhere"') == ["docs/guide.md has no heading 'Nowhere'"]
    assert _scan(tree, '# docs/guide.md, "No\n# where"') == [
        "docs/guide.md has no heading 'No where'"
    ]
    assert _scan(tree, "[x](guide.md#nowhere)", "docs/other.md") == [
        "guide.md has no heading #nowhere"]
    assert _scan(tree, "the contract is `../shared/design/API.md`") == [
        "no such document in the repository",
        "a path outside the repository (the design brief's folders)",
    ]
    assert _scan(tree, "copied from /work/shared/notes.txt") == [
        "an absolute path outside the repository"]
    assert _scan(tree, 'Path("/tmp/build_x/bin/tool")') == [
        "a build machine's path (a build tree or environment under /tmp)"]
    assert _scan(tree, "data = '../../../elsewhere/x.toml'") == [
        "a relative path that leaves the repository"]
    assert _scan(tree, "see `tests/nothing_here.py`", "docs/other.md") == [
        "no such path in the repository"]


def test_github_slugs() -> None:
    assert github_slug("§6 Ballast hydraulics (quasi-static network)") == (
        "6-ballast-hydraulics-quasi-static-network")
    assert github_slug("`floatdock.report`") == "floatdockreport"
    assert github_slug("Model, state, workspace") == "model-state-workspace"
