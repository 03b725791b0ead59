"""The student's exercise file as libclang sees it: its tokens, its function definitions and
the expression nodes inside them, with byte offsets into the file's text (the edits of the
repair search are splices of that text)."""
import re
from dataclasses import dataclass, field
from pathlib import Path

from ..common import WorkbookError


def cindex():
    try:
        import clang.cindex as ci
    except ImportError:
        ci = None
    if ci is None and Path("/usr/lib/python3/dist-packages/clang").is_dir():
        import sys   # a python3 of one's own (pyenv, a venv) does not see Debian's packages
        sys.path.append("/usr/lib/python3/dist-packages")
        try:
            import clang.cindex as ci
        except ImportError:
            ci = None
    if ci is None:
        raise WorkbookError("the repair search parses your file with libclang's Python bindings, "
                            "which are missing: install the Debian package python3-clang-14 "
                            "(./workbook hint installs it when run as root)")
    if not getattr(cindex, "configured", False):
        for lib in ("/usr/lib/llvm-14/lib/libclang.so.1", "/usr/lib/x86_64-linux-gnu/libclang-14.so.1"):
            if Path(lib).exists():
                try:
                    ci.Config.set_library_file(lib)
                except Exception:
                    pass
                break
        cindex.configured = True
    return ci


@dataclass
class Node:
    kind: str
    start: int
    end: int
    type: str            # canonical type spelling, without const and reference
    spelling: str
    children: list = field(default_factory=list, repr=False)
    parent: "Node" = field(default=None, repr=False)
    cursor: object = field(default=None, repr=False)
    function: "Function" = field(default=None, repr=False)

    def text(self, src):
        return src.text[self.start:self.end]


@dataclass
class Function:
    name: str
    start: int            # the definition's extent, signature included
    end: int
    body: Node = field(repr=False)
    params: list          # [(name, type)]
    header_declared: bool  # an exercise of the contract (declared in a header), not a helper
    qualified: bool        # defined as ns::name (the batch build renames unqualified ones only)
    name_offset: int
    result: str
    param_spellings: list
    arguments: list = field(default_factory=list)   # the PARM_DECL cursors
    namespace: str = ""                              # "wb" (where the definition is)
    contract_names: list = field(default_factory=list)   # the parameters' names in the header


class Source:
    """Parses `path` with `flags` (the -I/-isystem/-std/-D of its compile command)."""

    def __init__(self, path, flags):
        ci = cindex()
        self.path = str(Path(path).resolve())
        self.text = Path(path).read_text()
        self.data = self.text.encode()
        if len(self.data) != len(self.text):   # libclang's offsets are bytes
            self.text = self.data.decode("latin-1")
        index = ci.Index.create()
        self.tu = index.parse(self.path, args=["-x", "c++"] + flags,
                              unsaved_files=[(self.path, self.data.decode("latin-1"))])
        self.errors = [d for d in self.tu.diagnostics if d.severity >= 3
                       and d.location.file and d.location.file.name == self.path]
        self.tokens = [(t.extent.start.offset, t.extent.end.offset, t.spelling, t.kind.name)
                       for t in self.tu.get_tokens(extent=self.tu.cursor.extent)
                       if t.location.file and t.location.file.name == self.path]
        self.functions = []
        self.nodes = []
        self.file_scope = {}   # name -> offsets of its declaration (renamed in the batch build)
        self._walk_top(self.tu.cursor)

    # ------------------------------------------------------------ helpers
    def line_of(self, offset):
        return self.text.count("\n", 0, offset) + 1

    def line_text(self, offset):
        s = self.text.rfind("\n", 0, offset) + 1
        e = self.text.find("\n", offset)
        return self.text[s:e if e >= 0 else len(self.text)]

    def tokens_in(self, start, end):
        return [t for t in self.tokens if t[0] >= start and t[1] <= end]

    def token_at_or_after(self, offset):
        for t in self.tokens:
            if t[0] >= offset:
                return t
        return None

    def function_at(self, offset):
        return next((f for f in self.functions if f.start <= offset < f.end), None)

    STATEMENT_PARENTS = ("COMPOUND_STMT", "FOR_STMT", "IF_STMT", "WHILE_STMT", "CXX_FOR_RANGE_STMT")
    WRITES = ("=", "+=", "-=", "*=", "/=", "<<", ".", "[", "(", "++", "--")

    def is_statement(self, n):
        """True for a simple statement (or a loop's or an if's head): a node whose parent is a
        block, a loop or an if and which is none of those itself."""
        return n.parent is not None and n.parent.kind in self.STATEMENT_PARENTS and \
            n.kind not in self.STATEMENT_PARENTS

    def written_at(self, function, name, before, follow=True):
        """The lines of `function`, before offset `before`, that give the local variable `name`
        its value: its declaration, the statements that begin with it (name = ..., name +=,
        name << ..., name.segment(...) += ..., name.setFromTriplets(...)) and, once (follow),
        those of the locals such a method call reads (t in K.setFromTriplets(t.begin(), ...))."""
        local = {n.spelling for n in self.nodes if n.function is function and n.kind == "VAR_DECL"}
        if name not in local:
            return set()
        lines, read = set(), set()
        for n in self.nodes:
            if n.function is not function or n.start >= before:
                continue
            if n.kind == "VAR_DECL" and n.spelling == name:
                after = [t[2] for t in self.tokens_in(n.start, n.end) if t[0] >= n.cursor.location.offset]
                if "=" in after or "{" in after:   # a value given, not only a size (K(3n, 3n))
                    lines.add(self.line_of(n.start))
            elif self.is_statement(n) and n.kind != "DECL_STMT" and n.end <= before:
                toks = self.tokens_in(n.start, n.end)
                if len(toks) > 1 and toks[0][2] == name and toks[1][2] in self.WRITES:
                    lines.add(self.line_of(n.start))
                    if toks[1][2] == "." and follow:
                        read |= {t[2] for t in toks[2:] if t[3] == "IDENTIFIER" and t[2] in local}
        for other in read - {name}:
            lines |= self.written_at(function, other, before, follow=False)
        return lines

    def unread_parameters(self, function):
        """[(index, name in the file or '' when unnamed, the header's name)] of the parameters
        the function never reads (the student may rename or leave one unnamed)."""
        used = {n.spelling for n in self.nodes if n.function is function and n.kind == "DECL_REF_EXPR"}
        names = function.contract_names
        return [(i, name, names[i] if i < len(names) and names[i] else name)
                for i, (name, _) in enumerate(function.params) if not name or name not in used]

    def unused_parameters(self, function):
        """[(contract name, type, line)] of the parameters the function never reads (unnamed
        ones included)."""
        return [(contract or f"#{i + 1}", function.arguments[i].type.spelling,
                 self.line_of(function.arguments[i].extent.start.offset))
                for i, _, contract in self.unread_parameters(function)]

    def in_main(self, cursor):
        f = cursor.location.file
        return f is not None and f.name == self.path

    # ------------------------------------------------------------ walking
    def _walk_top(self, cursor):
        ci = cindex()
        K = ci.CursorKind
        for c in cursor.get_children():
            if not self.in_main(c):
                continue
            if c.kind in (K.NAMESPACE, K.LINKAGE_SPEC) or (c.kind == K.NAMESPACE and not c.spelling):
                self._walk_top(c)
            elif c.kind in (K.FUNCTION_DECL, K.FUNCTION_TEMPLATE) and c.is_definition():
                self._function(c)
            elif c.kind in (K.VAR_DECL, K.FUNCTION_DECL, K.STRUCT_DECL, K.CLASS_DECL,
                            K.TYPE_ALIAS_DECL, K.TYPEDEF_DECL, K.ENUM_DECL) and c.spelling:
                canon = c.canonical
                if canon.location.file and canon.location.file.name == self.path:
                    self.file_scope.setdefault(c.spelling, []).append(c.location.offset)

    def _function(self, c):
        ci = cindex()
        K = ci.CursorKind
        body = next((x for x in c.get_children() if x.kind == K.COMPOUND_STMT), None)
        if body is None:
            return
        canon = c.canonical
        header_declared = not (canon.location.file and canon.location.file.name == self.path)
        toks = self.tokens_in(c.extent.start.offset, body.extent.start.offset)
        name_tok = next((t for t in toks if t[2] == c.spelling and t[0] >= c.location.offset - 0),
                        None)
        qualified = False
        if name_tok:
            i = toks.index(name_tok)
            qualified = i > 0 and toks[i - 1][2] == "::"
        params = [(a.spelling, canonical(a.type)) for a in c.get_arguments()]
        f = Function(c.spelling, c.extent.start.offset, c.extent.end.offset, None, params,
                     header_declared, qualified, name_tok[0] if name_tok else c.location.offset,
                     c.result_type.spelling, [a.type.spelling for a in c.get_arguments()],
                     list(c.get_arguments()), namespace_of(c),
                     [a.spelling for a in canon.get_arguments()] if header_declared else [])
        if not header_declared:
            self.file_scope.setdefault(c.spelling, []).append(f.name_offset)
        f.body = self._node(body, None, f)
        self.functions.append(f)

    def _node(self, c, parent, function):
        n = Node(c.kind.name, c.extent.start.offset, c.extent.end.offset, canonical(c.type),
                 c.spelling, [], parent, c, function)
        self.nodes.append(n)
        for ch in c.get_children():
            if ch.location.file is None or not self.in_main(ch):
                continue
            if ch.extent.start.offset < n.start or ch.extent.end.offset > n.end:
                continue   # implicit nodes with odd extents
            n.children.append(self._node(ch, n, function))
        return n


def namespace_of(cursor):
    out, p = [], cursor.semantic_parent
    while p is not None and p.kind.name == "NAMESPACE":
        out.append(p.spelling)
        p = p.semantic_parent
    return "::".join(reversed(out))


def canonical(t):
    """A type's spelling without const, volatile and references (its canonical form)."""
    try:
        t = t.get_canonical()
        if t.kind.name in ("LVALUEREFERENCE", "RVALUEREFERENCE"):
            t = t.get_pointee()
        s = t.spelling
    except Exception:
        return ""
    s = re.sub(r"\b(const|volatile)\b", "", s)
    return re.sub(r"\s+", " ", s).strip()


def compile_flags(command):
    """The flags libclang needs from a compile command (includes, defines, the standard)."""
    import shlex
    words = shlex.split(command)
    out, i = [], 0
    while i < len(words):
        w = words[i]
        if w in ("-I", "-isystem", "-D") and i + 1 < len(words):
            out += [w, words[i + 1]]
            i += 2
            continue
        if w.startswith(("-I", "-D", "-std=")) or w.startswith("-isystem"):
            out.append(w)
        i += 1
    return out
