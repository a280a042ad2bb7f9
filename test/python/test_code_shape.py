"""The code's shape, kept: no function in src/ over 80 lines, no file in src/ros over 400 lines,
and the controller's headers and sources include nothing of the simulator.

Function lengths are counted from the first line of the signature to the closing brace. The scan
is lexical (comments and string literals removed, braces matched); a brace opens a function body
when the text before it at namespace or class scope is a signature. The exceptions are tables
(data, one entry per line, no logic) and are named below with their reason."""
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MAX_FUNCTION_LINES = 80
MAX_ROS_FILE_LINES = 400

# (file, function name): why it may be longer.
TABLES = {
    ("src/core/controller.cpp", "params"): "the controller's parameter table (one entry each)",
    ("src/core/force_field.cpp", "params"): "the force field's parameter table",
}
SCOPE = re.compile(r"\b(namespace|class|struct|enum|union)\b[^()]*$|extern\s*\"C\"\s*$")


def strip(text):
    """Comments and string/char literals blanked, newlines kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            if c == '"' and i > 0 and text[i - 1] == "R":  # raw string R"x(...)x"
                k = text.find("(", i)
                delim = ")" + text[i + 1:k] + '"'
                j = text.find(delim, k)
                j = n if j < 0 else j + len(delim)
            else:
                j = i + 1
                while j < n and text[j] != c:
                    j += 2 if text[j] == "\\" else 1
                j += 1
            out.append(c + "\n" * text.count("\n", i, j) + c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, number of lines) of every function body at namespace or class scope."""
    text = strip(open(path, encoding="utf-8").read())
    found, stack, last = [], [], 0  # stack: 'scope' | 'function' | 'other'
    for i, c in enumerate(text):
        if c in ";{}":
            if c == "{":
                head = text[last:i]
                inside_function = any(k not in ("scope", "init") for k in stack)
                if inside_function:
                    stack.append("other")
                elif re.search(r"\)\s*:", head) and re.match(r"\w", text[i - 1]):
                    stack.append("init")  # a constructor's member initialiser x_{...}
                    continue
                elif SCOPE.search(head.strip()):
                    stack.append("scope")
                elif re.search(r"\)\s*(const|noexcept|override|final|->[^{]*|\s|:[^{]*)*$", head) \
                        and not re.search(r"=\s*$|=\s*\[", head):
                    m = re.search(r"([~\w:]+)\s*\(", head)
                    name = m.group(1).split("::")[-1] if m else "?"
                    start = text.count("\n", 0, last + len(head) - len(head.lstrip())) + 1
                    stack.append(("function", name, start))
                else:
                    stack.append("other")
            elif c == "}" and stack:
                kind = stack.pop()
                if kind == "init":
                    continue
                if isinstance(kind, tuple):
                    _, name, start = kind
                    found.append((name, start, text.count("\n", 0, i) + 1 - start + 1))
            last = i + 1
    return found


def sources(folder):
    for d, _, names in os.walk(os.path.join(ROOT, folder)):
        for n in sorted(names):
            if n.endswith((".cpp", ".hpp", ".h")):
                yield os.path.join(d, n)


def test_counter_sees_a_long_function_and_skips_tables(tmp_path):
    body = "\n".join("  x += %d;" % i for i in range(85))
    src = tmp_path / "a.cpp"
    src.write_text("namespace a {\n// }\nint f(int x) {\n%s\n  return x;\n}\n"
                   "const int t[] = {\n1,\n};\nstruct S {\n  void g() const { if (1) {} }\n"
                   "  S(int a)\n      : a_{a}, b_(a) {\n%s\n  }\n  int a_, b_;\n};\n}\n"
                   % (body, body))
    got = {name: lines for name, _, lines in functions(str(src))}
    assert got == {"f": 88, "g": 1, "S": 88}


def test_no_function_in_src_is_over_80_lines():
    long = []
    for path in sources("src"):
        rel = os.path.relpath(path, ROOT)
        for name, start, lines in functions(path):
            if lines > MAX_FUNCTION_LINES and (rel, name) not in TABLES:
                long.append("%s:%d %s (%d lines)" % (rel, start, name, lines))
    assert not long, "functions over %d lines:\n  " % MAX_FUNCTION_LINES + "\n  ".join(long)


def test_every_named_exception_is_still_a_long_table():
    """An exception that is no longer needed is dropped from the list, not kept."""
    for (rel, name), why in TABLES.items():
        lengths = [lines for n, _, lines in functions(os.path.join(ROOT, rel)) if n == name]
        assert lengths and max(lengths) > MAX_FUNCTION_LINES, "%s %s (%s)" % (rel, name, why)


def test_no_file_in_src_ros_is_over_400_lines():
    big = []
    for path in sources("src/ros"):
        n = sum(1 for _ in open(path, encoding="utf-8"))
        if n > MAX_ROS_FILE_LINES:
            big.append("%s (%d lines)" % (os.path.relpath(path, ROOT), n))
    assert not big, "files over %d lines: %s" % (MAX_ROS_FILE_LINES, ", ".join(big))


def test_the_controller_includes_nothing_of_the_simulator():
    bad = []
    for folder in ("include/pioneer_tracking/core", "src/core"):
        for path in sources(folder):
            for n, line in enumerate(open(path, encoding="utf-8"), 1):
                if re.match(r'\s*#\s*include\s*[<"]pioneer_tracking/(sim|io|ros)/', line):
                    bad.append("%s:%d %s" % (os.path.relpath(path, ROOT), n, line.strip()))
    assert not bad, "\n".join(bad)
