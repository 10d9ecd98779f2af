"""The documentation cannot drift from the code (issue 28 item 3):
- every relative link and image of README.md, CHANGELOG.md and docs/*.md points to a file that
  exists, and every #anchor into a Markdown file to one of its headings (GitHub's slugs);
- every option in the usage that `Allrun -help`, `Allstudy -help` and `Allwallmap -help`
  print is a row of its table in docs/user-guide.md (`## Allrun options`, ...), and every
  option of those tables is accepted by its script: `<script> <option> [<value>] -help` exits
  0 (the parser takes the option, then -help stops it before anything runs), or 2 where the
  table says the option is refused. The control: an option no script knows makes Allrun exit 2.
"""
import os
import re
import subprocess
import tempfile
import unittest

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CASE = os.path.join(TOP, "cases", "bubblingBed")
GUIDE = os.path.join(TOP, "docs", "user-guide.md")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^```.*?^```", re.MULTILINE | re.DOTALL)
INLINE_CODE = re.compile(r"`[^`\n]*`")


def markdown_files():
    files = [os.path.join(TOP, "README.md"), os.path.join(TOP, "CHANGELOG.md")]
    docs = os.path.join(TOP, "docs")
    files += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    return files


def prose(path):
    """The file's text without code blocks and inline code, whose brackets are not links."""
    with open(path, encoding="utf-8") as f:
        return INLINE_CODE.sub("", FENCE.sub("", f.read()))


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    with open(path, encoding="utf-8") as f:
        text = FENCE.sub("", f.read())
    return {slug(m.group(1)) for m in re.finditer(r"^#+\s+(.*)$", text, re.MULTILINE)}


def links(path):
    for target in LINK.findall(prose(path)):
        if re.match(r"^[a-z]+://|^mailto:", target):
            continue
        yield target


def guide_table(script):
    """{option: (argument cell, what cell)} of the user guide's `## <script> options` table."""
    with open(GUIDE, encoding="utf-8") as f:
        text = f.read()
    m = re.search(rf"^## {script} options\s*$(.*?)(?=^## |\Z)", text, re.MULTILINE | re.DOTALL)
    if not m:
        raise AssertionError(f"{GUIDE} has no '## {script} options' section")
    rows = {}
    for line in m.group(1).splitlines():
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]
        if len(cells) >= 3 and re.fullmatch(r"`-[\w*-]+`", cells[0]):
            rows[cells[0].strip("`")] = (cells[1], cells[2])
    return rows


def usage_options(script):
    """The options of the synopsis that `<script> -help` prints (without Allstudy's and
    Allwallmap's list of the Allrun options they pass through)."""
    out = subprocess.run([os.path.join(CASE, script), "-help"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, f"{script} -help exited {out.returncode}: {out.stderr}"
    lines = out.stdout.splitlines()
    start = next(i for i, line in enumerate(lines) if line.strip().startswith(f"{script} ["))
    synopsis = [lines[start]]
    for line in lines[start + 1:]:
        if not re.match(r"^\s+\S", line):
            break
        synopsis.append(line)
    text = re.sub(r"\[Allrun options:[^\]]*\]", "", " ".join(synopsis))
    return set(re.findall(r"(?:(?<=[\[\s|]))(-[A-Za-z]+)", text)), out.stdout


def sample_value(argument):
    """A value the parser takes for a table's argument cell: the first of its alternatives
    when that is a word (contact|net -> contact), else a number."""
    cell = argument.strip().strip("`").strip('"')
    first = re.split(r"\\\||\|", cell)[0].strip().strip("`").strip('"')
    if re.fullmatch(r"[A-Za-z][\w.]*", first):
        return first
    return "1"


def broken_links(paths):
    """The relative links and images of these Markdown files whose file, or whose heading
    anchor in a Markdown target, does not exist."""
    missing = []
    for path in paths:
        for target in links(path):
            file_part, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            where = os.path.relpath(path, TOP)
            if not os.path.exists(resolved):
                missing.append(f"{where}: {target} (no such file)")
            elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                missing.append(f"{where}: {target} (no heading with that anchor)")
    return missing


class Links(unittest.TestCase):
    def test_relative_links_and_images_exist(self):
        missing = broken_links(markdown_files())
        self.assertEqual(missing, [], "broken links:\n" + "\n".join(missing))

    def test_the_check_sees_a_broken_link(self):
        # the control: a page with a good link, a link to a missing file, a missing image and
        # a link to a heading that is not there; the check must name the three broken ones
        with tempfile.TemporaryDirectory() as d:
            page = os.path.join(d, "page.md")
            with open(page, "w") as f:
                f.write("# Page\n\n## A heading\n\nsee [here](#a-heading), [this](nowhere.md), "
                        "![x](figures/y.png) and [that](page.md#no-such-heading)\n")
            found = broken_links([page])
        self.assertEqual(len(found), 3, found)
        self.assertIn("nowhere.md (no such file)", found[0])
        self.assertIn("figures/y.png (no such file)", found[1])
        self.assertIn("page.md#no-such-heading (no heading with that anchor)", found[2])


class Options(unittest.TestCase):
    def check_script(self, script):
        usage, text = usage_options(script)
        table = guide_table(script)
        self.assertIn("-help", usage)
        self.assertEqual(sorted(usage - set(table)), [],
                         f"options of `{script} -help` missing from docs/user-guide.md's table")
        for option, (argument, what) in table.items():
            if option == "-*":
                continue
            args = [option] if argument.strip("`") in ("none", "") else [option, sample_value(argument)]
            out = subprocess.run([os.path.join(CASE, script), *args, "-help"], capture_output=True, text=True,
                                 timeout=60)
            expected = 2 if what.startswith("refused") else 0
            self.assertEqual(out.returncode, expected,
                             f"{script} {' '.join(args)} -help exited {out.returncode}, not {expected}: {out.stderr}")

    def test_allrun(self):
        self.check_script("Allrun")

    def test_allstudy(self):
        self.check_script("Allstudy")

    def test_allwallmap(self):
        self.check_script("Allwallmap")

    def test_unknown_option_is_refused(self):
        # the control of "accepted": Allrun's parser stops at an option it does not know
        out = subprocess.run([os.path.join(CASE, "Allrun"), "-notAnOption", "1", "-help"], capture_output=True,
                             text=True, timeout=60)
        self.assertEqual(out.returncode, 2)


class RoundoffTable(unittest.TestCase):
    """docs/validation.md's round-off table is what spreadTable.py makes of docs/data/roundoff."""
    def test_block_is_regenerated_unchanged(self):
        out = subprocess.run(["/usr/bin/python3", os.path.join(TOP, "tests", "validation", "spreadTable.py"),
                              "--logs", os.path.join(TOP, "docs", "data", "roundoff")],
                             capture_output=True, text=True, timeout=60, check=True)
        with open(os.path.join(TOP, "docs", "validation.md"), encoding="utf-8") as f:
            text = f.read()
        m = re.search(r"<!-- roundoff-table: begin[^\n]*-->\n(.*?)\n<!-- roundoff-table: end -->", text, re.DOTALL)
        self.assertIsNotNone(m, "docs/validation.md has no roundoff-table block")
        self.assertEqual(m.group(1).strip(), out.stdout.split("\n", 1)[1].strip())


if __name__ == "__main__":
    unittest.main()
