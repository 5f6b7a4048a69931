#!/usr/bin/python3
"""The documentation holds together: every relative link in a tracked Markdown file reaches a
tracked file (and a heading of it, for a link with #anchor); no tracked file points outside the
repository or into a git-ignored folder; the results tables `make report` writes sit between its
markers; README.md stays within 250 lines and each case README within 150; and no number is dated
by a work-period counter."""
import os
import re
import subprocess
import sys
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import report  # noqa: E402  (the markers and table headers make report writes)

README_MAX_LINES = 250
CASE_README_MAX_LINES = 150
# Built from pieces, so that this file does not match its own patterns.
OUTSIDE = re.compile(r"\.\./" + "shared" + r"|\b" + "DESIGN" + r"\.md\b|\b" + "DESIGN" + r" §")
WORD = "ses" + "sion"
WORK_PERIOD = re.compile(r"\b" + WORD + r"s?\b", re.I)
# Open MPI's own term (its per-process "session directory"), the one allowed use.
MPI_TERMS = re.compile(WORD + r"(_base|_directory| director| folder)|OpenMpi" + WORD, re.I)
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")


def git(*args):
    return subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True,
                          check=True).stdout


def tracked_files():
    return [p for p in git("ls-files", "-z").split("\0") if p]


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, blanks to hyphens."""
    text = re.sub(r"`|\*\*|__", "", heading.strip().lower())
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def prose_lines(text):
    """The lines of a Markdown text outside fenced code blocks, with inline code removed."""
    fenced = False
    for number, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if not fenced:
            yield number, re.sub(r"`[^`]*`", "``", line)


def links(text):
    """(line number, target) of every inline link and image outside code, also one whose text
    runs over several lines."""
    numbered = list(prose_lines(text))
    prose = "\n".join(line for _, line in numbered)
    starts = [0]
    for _, line in numbered:
        starts.append(starts[-1] + len(line) + 1)
    for m in LINK.finditer(prose):
        k = max(i for i, s in enumerate(starts) if s <= m.start())
        yield numbered[min(k, len(numbered) - 1)][0], m.group(1)


def anchors(text):
    found, seen = set(), {}
    for _, line in prose_lines(text):
        m = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m:
            s = slug(m.group(1))
            n = seen.get(s, 0)
            seen[s] = n + 1
            found.add(s if n == 0 else f"{s}-{n}")
    return found


class DocsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        try:
            cls.files = tracked_files()
        except (OSError, subprocess.CalledProcessError):
            raise unittest.SkipTest("not a git checkout: the tracked files are not known")
        cls.file_set = set(cls.files)
        cls.dirs = {os.path.dirname(p) for p in cls.files}
        for p in list(cls.dirs):
            while p:
                p = os.path.dirname(p)
                cls.dirs.add(p)
        cls.markdown = [p for p in cls.files if p.endswith(".md")]

    def read(self, path):
        with open(os.path.join(ROOT, path), encoding="utf-8") as f:
            return f.read()

    def test_relative_links_reach_tracked_files(self):
        broken = []
        for md in self.markdown:
            for number, target in links(self.read(md)):
                if re.match(r"[a-z][a-z0-9+.-]*:", target, re.I):
                    continue  # https:, mailto:
                path, _, anchor = target.partition("#")
                where = f"{md}:{number}: {target}"
                if path.startswith("/"):
                    broken.append(f"{where}: an absolute path")
                    continue
                resolved = os.path.normpath(os.path.join(os.path.dirname(md), path)) if path \
                    else md
                if resolved.startswith(".."):
                    broken.append(f"{where}: outside the repository")
                elif resolved not in self.file_set and resolved not in self.dirs:
                    broken.append(f"{where}: no tracked file {resolved}")
                elif anchor and resolved.endswith(".md") and resolved in self.file_set \
                        and anchor not in anchors(self.read(resolved)):
                    broken.append(f"{where}: no heading #{anchor} in {resolved}")
        self.assertEqual(broken, [], "\n" + "\n".join(broken))

    def lines_matching(self, matches):
        """'path:line: text' of every line of a tracked file for which matches(line) holds."""
        found = []
        for path in self.files:
            try:
                with open(os.path.join(ROOT, path), "rb") as f:
                    text = f.read().decode("utf-8", "ignore")
            except OSError:
                continue
            for number, line in enumerate(text.splitlines(), 1):
                if matches(line):
                    found.append(f"{path}:{number}: {line.strip()[:100]}")
        return found

    def test_nothing_refers_outside_the_repository(self):
        found = self.lines_matching(lambda line: OUTSIDE.search(line))
        self.assertEqual(found, [], "\n" + "\n".join(found))

    def test_no_work_period_counter(self):
        found = self.lines_matching(lambda line: WORK_PERIOD.search(MPI_TERMS.sub("", line)))
        self.assertEqual(found, [], "\n" + "\n".join(found))

    def test_no_link_into_an_ignored_folder(self):
        ignored = []
        for md in self.markdown:
            for number, target in links(self.read(md)):
                path = target.partition("#")[0]
                if not path or re.match(r"[a-z][a-z0-9+.-]*:", path, re.I):
                    continue
                resolved = os.path.normpath(os.path.join(os.path.dirname(md), path))
                r = subprocess.run(["git", "-C", ROOT, "check-ignore", "-q", resolved])
                if r.returncode == 0:
                    ignored.append(f"{md}:{number}: {target}")
        self.assertEqual(ignored, [], "\n" + "\n".join(ignored))

    def results_tables(self, path):
        """Line numbers of the results-table headers make report writes, and of its markers."""
        headers = {"| " + report.RUN_COLUMNS + " |", "| " + report.README_COLUMNS + " |"}
        lines = self.read(path).splitlines()
        tables = [k for k, l in enumerate(lines) if l.strip() in headers]
        begins = [k for k, l in enumerate(lines) if l.strip() == report.README_BEGIN]
        ends = [k for k, l in enumerate(lines) if l.strip() == report.README_END]
        return tables, begins, ends

    def test_results_tables_sit_between_the_markers(self):
        readmes = ["README.md"] + sorted(
            p for p in self.files if re.fullmatch(r"geometries/[^/]+/README\.md", p))
        for path in readmes:
            tables, begins, ends = self.results_tables(path)
            case_dir = os.path.dirname(path)
            if path == "README.md" or f"{case_dir}/validation.runs" in self.file_set:
                self.assertTrue(begins, f"{path}: no make report markers")
            if not begins and not ends:
                self.assertEqual(tables, [], f"{path}: a results table without markers")
                continue
            self.assertEqual((len(begins), len(ends)), (1, 1), f"{path}: one begin, one end")
            self.assertLess(begins[0], ends[0], f"{path}: the markers in order")
            self.assertEqual(len(tables), 1, f"{path}: one results table")
            self.assertTrue(begins[0] < tables[0] < ends[0],
                            f"{path}:{tables[0] + 1}: the results table outside the markers")

    def test_readme_lengths(self):
        with open(os.path.join(ROOT, "README.md")) as f:
            n = len(f.read().splitlines())
        self.assertLessEqual(n, README_MAX_LINES, "README.md")
        long = []
        for p in self.files:
            if re.fullmatch(r"geometries/[^/]+/README\.md", p):
                n = len(self.read(p).splitlines())
                if n > CASE_README_MAX_LINES:
                    long.append(f"{p}: {n} lines")
        self.assertEqual(long, [], f"case READMEs over {CASE_README_MAX_LINES} lines")

    def test_the_slug_of_a_heading(self):
        self.assertEqual(slug("The transform ξ = x, ζ = y − h(x)"), "the-transform-ξ--x-ζ--y--hx")
        self.assertEqual(slug("`gauges.csv`"), "gaugescsv")
        self.assertEqual(anchors("# A\n```\n# not\n```\n## A\n"), {"a", "a-1"})
        self.assertEqual(list(links("x\n![two\nlines](a.png) `[no](b.md)`\n```\n[no](c.md)\n```\n"
                                    "[yes](d.md#e)\n")), [(2, "a.png"), (7, "d.md#e")])


if __name__ == "__main__":
    unittest.main()
