"""The error model's generators: each turns the parsed file (source.Source) and one rule of
error_model.json into candidate edits of the file's text. An edit is a splice (start, end,
new text) plus what it tells the student: the rule's kind and the expression it touches."""
import json
import re
from dataclasses import dataclass
from pathlib import Path

from .batch import splice

MODEL = Path(__file__).with_name("error_model.json")

ARITH = {"+", "-", "*", "/"}
ASSIGN = {"=", "+=", "-=", "*=", "/="}
FLOATISH = re.compile(r"^(double|float|long double)$|Eigen::|Matrix|Vector|Array|Sparse")
INTEGER = re.compile(r"^(int|long|long long|unsigned( int| long)?|short|std::size_t|size_t|"
                     r"unsigned long|long int|std::ptrdiff_t|ptrdiff_t)$")


INERT_CALLS = {"reserve"}   # their arguments change no result (a capacity): no edit there

LOOP_RULES = {"term_dropped", "literal_value", "compare_strict", "compare_strict_gt", "variable",
              "loop_bound", "factor_too_many", "plus_minus"}


@dataclass(frozen=True)
class Edit:
    start: int
    end: int
    text: str
    rule: str
    kind: str
    cost: int
    old: str = ""        # the text the edit replaces
    span: tuple = None   # the expression shown to the student (default: the replaced text)

    def overlaps(self, other):
        return self.start < other.end and other.start < self.end

    @property
    def shown(self):
        """(start, end) of the expression shown to the student."""
        return self.span or (self.start, self.end)


PAST_THE_END = re.compile(r"(<\s*[\w.\[\]()]+\.(size|rows|cols)\(\)\s*\+\s*\d+"
                          r"|<=\s*[\w.\[\]()]+\.(size|rows|cols)\(\))\s*;")


def runs_past_the_end(src, e):
    """True when the edit makes a for loop's condition run its index up to a container's
    size or beyond (i < E.rows() + 1, i <= v.size()): such a "repair" reads past the end, and
    can pass the tests only by the luck of undefined behaviour."""
    start = src.text.rfind("for", 0, e.start)
    if start < 0 or src.text.find(")", e.end) < 0:
        return False
    line_end = src.text.find("\n", e.end)
    edited = src.text[start:e.start] + e.text + src.text[e.end:line_end if line_end >= 0 else None]
    return bool(PAST_THE_END.search(edited))


def rules(extra=()):
    table = json.loads(MODEL.read_text())["rules"]
    return table + list(extra)


def generate(src, rule_table, functions=None):
    """Every edit the rules allow inside the bodies of `functions` (default: all of them),
    without duplicates (the same splice from two rules keeps the cheaper)."""
    out = {}
    ctx = Context(src, functions)
    loops = [c for n in ctx.nodes if n.kind == "FOR_STMT" for c in n.children[1:2]]
    inert = [(a.start, a.end) for n in ctx.nodes if n.kind == "CALL_EXPR" and
             n.spelling in INERT_CALLS for a in call_arguments(ctx, n)]
    for rule in rule_table:
        gen = GENERATORS.get(rule["match"])
        if gen is None:
            continue
        for item in gen(ctx, rule):
            start, end, text = item[:3]
            if src.text[start:end] == text or any(a <= start and end <= b for a, b in inert):
                continue
            kind = rule["kind"]
            if rule["id"] in LOOP_RULES and any(c.start <= start and end <= c.end for c in loops):
                kind = "this loop's bound"   # a slip in a for condition is the loop's bound
            if len(item) > 4:   # the generator names what the kind speaks of ({name})
                kind = kind.format(**item[4])
            e = Edit(start, end, text, rule["id"], kind, int(rule.get("cost", 2)),
                     src.text[start:end], item[3] if len(item) > 3 and item[3] else (start, end))
            key = (start, end, text)
            if key not in out or out[key].cost > e.cost:
                out[key] = e
    return sorted(out.values(), key=lambda e: (e.cost, e.start, e.end, e.text))


class Context:
    def __init__(self, src, functions):
        self.src = src
        self.cache = {}
        names = None if functions is None else set(functions)
        self.functions = [f for f in src.functions if names is None or f.name in names]
        self.nodes = [n for n in src.nodes if n.function in self.functions
                      and n.start >= n.function.body.start]

    def text(self, n):
        return self.src.text[n.start:n.end]

    def exprs(self):
        return [n for n in self.nodes if n.kind.endswith("_EXPR") or n.kind.endswith("OPERATOR")
                or n.kind.endswith("_LITERAL")]


# ------------------------------------------------------------------ shapes of expressions

def outer(n):
    """The outermost node with the same extent as n (implicit casts wrap expressions)."""
    while n.parent is not None and n.parent.start == n.start and n.parent.end == n.end \
            and n.parent.kind in ("UNEXPOSED_EXPR", "PAREN_EXPR") and n.parent.kind != "PAREN_EXPR":
        n = n.parent
    return n


def inner(n):
    while n.kind == "UNEXPOSED_EXPR" and len(n.children) == 1 and \
            n.children[0].start == n.start and n.children[0].end == n.end:
        n = n.children[0]
    return n


def operator_parts(ctx, n, shifts=False):
    """(op, op_start, op_end, operands) of a builtin or overloaded operator, else None (for
    << and >> only with shifts: they are streams and Eigen's comma initializer)."""
    src = ctx.src
    if n.kind in ("BINARY_OPERATOR", "COMPOUND_ASSIGNMENT_OPERATOR") and len(n.children) == 2:
        a, b = n.children
        tok = src.token_at_or_after(a.end)
        if tok and tok[1] <= b.start:
            return tok[2], tok[0], tok[1], [a, b]
    if n.kind == "UNARY_OPERATOR" and len(n.children) == 1:
        toks = src.tokens_in(n.start, n.end)
        if toks and toks[0][1] <= n.children[0].start:
            return toks[0][2], toks[0][0], toks[0][1], [n.children[0]]
    if n.kind == "CALL_EXPR" and n.spelling.startswith("operator") and \
            n.spelling[8:] not in (("()", "[]", "") if shifts else ("()", "[]", "", "<<", ">>")) \
            and not n.spelling[8:9].isalpha():
        op = n.spelling[8:]
        opnode = [c for c in n.children if inner(c).spelling == n.spelling and
                  src.text[c.start:c.end].strip() == op]
        operands = [c for c in n.children if c not in opnode]
        if len(opnode) == 1 and 1 <= len(operands) <= 2:
            return op, opnode[0].start, opnode[0].end, operands
    return None


def is_matrix(type_):
    """True for a matrix type (sparse, or dense with other than one column), not a vector."""
    return "SparseMatrix" in type_ or bool(re.search(r"Matrix<[^,]+, -?\d+, -?\d+", type_)) \
        and not re.search(r"Matrix<[^,]+, -?\d+, 1\b", type_)


def is_floatish(n):
    return bool(FLOATISH.search(n.type)) and "bool" != n.type


def is_integer(n):
    return bool(INTEGER.match(n.type))


def simple(ctx, n):
    """The node's text, parenthesised unless it is one token, a call or already parenthesised."""
    t = ctx.text(n)
    call = re.fullmatch(r"[\w.:]+\((.*)\)", t, re.S)   # f(a, b), m.size(): binds tightest
    if re.fullmatch(r"[\w.]+(\[\w+\])?", t) or (t.startswith("(") and t.endswith(")")
                                                  and balanced(t[1:-1])) or \
            (call and balanced(call.group(1))):
        return t
    return f"({t})"


def balanced(t):
    depth = 0
    for ch in t:
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if depth < 0:
            return False
    return depth == 0


def term_positions(ctx):
    """Expressions that stand as a whole term: operands of + and -, right-hand sides, returned
    and initialising values, call arguments (the places a sign or a factor goes)."""
    seen, out = set(), []

    def add(n):
        n = inner(n)
        if (n.start, n.end) not in seen and n.end > n.start:
            seen.add((n.start, n.end))
            out.append(n)
    for n in ctx.exprs():
        parts = operator_parts(ctx, n)
        if parts and parts[0] in ("+", "-") and len(parts[3]) == 2:
            for x in parts[3]:
                add(x)
        elif parts and parts[0] in ASSIGN and len(parts[3]) == 2:
            add(parts[3][1])
        elif n.kind == "CALL_EXPR" and not n.spelling.startswith("operator"):
            for x in call_arguments(ctx, n):
                add(x)
        elif n.kind == "INIT_LIST_EXPR":
            for x in n.children:
                add(x)
        elif n.spelling == "operator," and not (outer(n).parent is not None and
                                                outer(n).parent.spelling == "operator,"):
            for x in comma_items(ctx, n) or []:   # Eigen's A << a, b, c
                add(x)
    for n in ctx.nodes:
        if n.kind == "RETURN_STMT" and n.children:
            add(n.children[0])
        elif n.kind == "VAR_DECL" and n.children:
            init = [c for c in n.children if c.kind.endswith("_EXPR") or c.kind.endswith("OPERATOR")
                    or c.kind.endswith("_LITERAL")]
            eq = [t for t in ctx.src.tokens_in(n.start, init[-1].start if init else n.start)
                  if t[2] == "="]
            if init and eq:   # `T x = e;`, not `T x(n, n)`, whose "initializer" is the declarator
                add(init[-1])
    return [n for n in out if is_floatish(n) and not ZERO.fullmatch(ctx.text(n).strip())]


ZERO = re.compile(r"0(\.0*)?([eE][+-]?\d+)?[fFlL]?|0?\.0+")   # a sign or a factor changes nothing


def call_arguments(ctx, n):
    """The argument nodes of a call (not the callee; for a call operator, f(a, b) of a
    lambda or A(i, j) of a matrix, and a subscript v[i], neither the object nor the operator)."""
    args = []
    for c in n.children:
        i = inner(c)
        if n.spelling in ("operator()", "operator[]") and (c is n.children[0] or
                                                         i.spelling == n.spelling):
            continue
        if i.kind in ("MEMBER_REF_EXPR",) and i.spelling == n.spelling and c is n.children[0]:
            continue   # the callee (obj.method)
        if i.kind == "DECL_REF_EXPR" and i.spelling == n.spelling and c is n.children[0]:
            continue
        if i.kind in ("TYPE_REF", "TEMPLATE_REF", "NAMESPACE_REF"):
            continue
        args.append(c)
    return args


# ------------------------------------------------------------------ generators

def gen_drop_unary(ctx, rule):
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and p[0] == rule["op"] and len(p[3]) == 1:
            yield p[1], p[2], "", (n.start, n.end)


def gen_negate(ctx, rule):
    for n in term_positions(ctx):
        p = operator_parts(ctx, n)
        if p and p[0] == "-" and len(p[3]) == 1:
            continue
        yield n.start, n.end, "-" + simple(ctx, n)


def gen_negate_condition(ctx, rule):
    for n in ctx.nodes:
        if n.kind in ("IF_STMT", "WHILE_STMT") and n.children:
            c = n.children[0]
            yield c.start, c.end, f"!({ctx.text(c)})"


def is_scalar(n):
    return n.type in ("double", "float", "int", "long", "long long") or is_integer(n)


def gen_swap_operator(ctx, rule):
    a, b = rule["ops"]
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and len(p[3]) == 2 and p[0] in (a, b):
            if "/" in (a, b) and not is_scalar(inner(p[3][1])):
                continue   # a matrix does not divide: that edit cannot compile
            yield p[1], p[2], b if p[0] == a else a, (n.start, n.end)


def gen_swap_operands(ctx, rule):
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and len(p[3]) == 2 and p[0] in rule["ops"]:
            x, y = p[3]
            yield n.start, n.end, f"{simple(ctx, y)} {p[0]} {simple(ctx, x)}"


def comma_items(ctx, n):
    """The values of an Eigen comma initializer `A << a, b, c` (n its outermost operator,)."""
    p = operator_parts(ctx, n, shifts=True)
    if not p or p[0] not in (",", "<<") or len(p[3]) != 2:
        return None
    left = inner(p[3][0])
    lp = operator_parts(ctx, left, shifts=True)
    if p[0] == "<<":
        return [p[3][1]]
    items = comma_items(ctx, left) if lp and lp[0] in (",", "<<") else None
    return None if items is None else items + [p[3][1]]


def argument_lists(ctx):
    """The items of each call (a lambda's and a matrix's call operator too), initializer list
    and Eigen comma initializer (A << a, b, c)."""
    for n in ctx.exprs():
        parent = outer(n).parent
        if n.kind == "CALL_EXPR" and (not n.spelling.startswith("operator") or
                                      n.spelling == "operator()"):
            yield call_arguments(ctx, n)
        elif n.kind == "INIT_LIST_EXPR":
            yield n.children
        elif n.spelling == "operator," and not (parent is not None and parent.spelling == "operator,"):
            yield comma_items(ctx, n) or []


def gen_swap_arguments(ctx, rule):
    for args in argument_lists(ctx):
        for i in range(len(args)):
            for j in range(i + 1, len(args)):
                x, y = args[i], args[j]
                if x.type and x.type == y.type and ctx.text(x) != ctx.text(y):
                    tx, ty = ctx.text(x), ctx.text(y)
                    between = ctx.src.text[x.end:y.start]
                    yield x.start, y.end, ty + between + tx


def in_template_arguments(ctx, n):
    """True for a literal between < and > (segment<3>, topLeftCorner<3, 3>: changing it changes
    a type, and the compiler reports a type's error once for every copy that makes it)."""
    toks = ctx.src.tokens
    i = next((k for k, t in enumerate(toks) if t[0] >= n.start), None)
    if i is None:
        return False
    j = i - 1
    while j >= 0 and (toks[j][2] == "," or toks[j][3] == "LITERAL"):
        j -= 1
    k = i + 1
    while k < len(toks) and (toks[k][2] == "," or toks[k][3] == "LITERAL"):
        k += 1
    return j >= 0 and toks[j][2] == "<" and k < len(toks) and toks[k][2] == ">"


def gen_literal(ctx, rule):
    for n in ctx.nodes:
        if n.kind == "INTEGER_LITERAL" and in_template_arguments(ctx, n):
            continue
        if n.kind == "INTEGER_LITERAL":
            t = ctx.text(n)
            try:
                v = int(t.rstrip("uUlL"), 0)
            except ValueError:
                continue
            for w in {v + 1, v - 1} - {v}:
                if w >= 0:
                    yield n.start, n.end, str(w)
        elif n.kind == "FLOATING_LITERAL":
            t = ctx.text(n)
            try:
                v = float(t.rstrip("fFlL"))
            except ValueError:
                continue
            for w in sorted({2 * v, v / 2, 1.0, 0.5} - {v}):   # 0.5: a weight of an average
                yield n.start, n.end, repr(w)


def gen_integer_division(ctx, rule):
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and p[0] == "/" and len(p[3]) == 2 and all(is_integer(inner(x)) for x in p[3]):
            x = p[3][0]
            yield x.start, x.end, f"static_cast<double>({ctx.text(x)})"


def gen_integer_type(ctx, rule):
    types = set(rule["types"])
    in_for = set()
    for n in ctx.nodes:
        if n.kind == "FOR_STMT":
            for c in n.children[:1]:
                in_for.update(range(c.start, c.end + 1))
    for n in ctx.nodes:
        if n.kind == "VAR_DECL" and n.start not in in_for:
            toks = ctx.src.tokens_in(n.start, n.end)
            words = [t for t in toks if t[2] not in ("const", "static", "constexpr")]
            if not words:
                continue
            first = words[0]
            if first[2] in types and is_integer(n) or first[2] == "float":
                if first[2] in ("std", "Eigen"):   # std::size_t, Eigen::Index
                    idx = toks.index(first)
                    last = toks[min(idx + 2, len(toks) - 1)]
                    yield first[0], last[1], "double"
                else:
                    yield first[0], first[1], "double"
    for i, t in enumerate(ctx.src.tokens):
        if t[2] in ("int", "float") and 0 < i < len(ctx.src.tokens) - 1 and \
                ctx.src.tokens[i - 1][2] == "<" and ctx.src.tokens[i + 1][2] == ">" and \
                any(f.body.start <= t[0] < f.body.end for f in ctx.functions):
            yield t[0], t[1], "double"


def gen_insert_factor(ctx, rule):
    factors = rule["factors"]
    scope = names_in_scope(ctx)
    for n in term_positions(ctx):
        for f in factors:
            if re.fullmatch(r"[A-Za-z_]\w*", f) and f not in scope.get(n.function.name, ()):
                continue
            yield n.start, n.end, f"{f} * {simple(ctx, n)}"


def gen_insert_variable_factor(ctx, rule):
    """A term multiplied or divided by one of the function's scalar variables (a frequency,
    a mass, a step that the formula has and the code lost)."""
    for f in ctx.functions:
        scalars = [t for t, _ in variables(ctx, f).get("double", [])]
        for n in term_positions(ctx):
            if n.function is not f:
                continue
            t = simple(ctx, n)
            for x in scalars:
                if x == ctx.text(n).strip():
                    continue
                yield n.start, n.end, f"{t} * {x}"
                yield n.start, n.end, f"{t} / {x}"


def gen_wrap(ctx, rule):
    """An exercise's own rule: each term position matching `type` (a regex) wrapped in each of
    `templates` ({} is the term; {index}, each subscript the term reads elements with: the i of
    dt * f[i])."""
    want = re.compile(rule.get("type", "."))
    for n in term_positions(ctx) + right_factors(ctx):
        if want.search(n.type):
            indices = sorted(set(re.findall(r"\[\s*(\w+)\s*\]", ctx.text(n))))
            for t in rule["templates"]:
                for i in (indices if "{index}" in t else [None]):
                    yield n.start, n.end, t.replace("{index}", i or "").replace("{}", simple(ctx, n))


def right_factors(ctx):
    """The right operands of products (the v of P * v: a factor missing there, M, belongs
    between the two)."""
    out = []
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and p[0] == "*" and len(p[3]) == 2:
            out.append(inner(p[3][1]))
    return out


def gen_drop_abs(ctx, rule):
    """std::abs(e) / fabs(e) -> e and -(e): an absolute value that hides a sign."""
    for n in ctx.exprs():
        if n.kind == "CALL_EXPR" and n.spelling in ("abs", "fabs") and len(call_arguments(ctx, n)) == 1:
            arg = simple(ctx, inner(call_arguments(ctx, n)[0]))
            yield n.start, n.end, arg
            yield n.start, n.end, f"-{arg}"


def gen_atan2(ctx, rule):
    """std::atan(y / x) -> std::atan2(y, x): an angle that loses its quadrant (atan's range is
    half a turn)."""
    for n in ctx.exprs():
        if n.kind == "CALL_EXPR" and n.spelling == "atan" and len(call_arguments(ctx, n)) == 1:
            arg = inner(call_arguments(ctx, n)[0])
            while arg.kind == "PAREN_EXPR" and len(arg.children) == 1:
                arg = inner(arg.children[0])
            p = operator_parts(ctx, arg)
            if p and p[0] == "/" and len(p[3]) == 2:
                y, x = (ctx.text(inner(c)) for c in p[3])
                name = ctx.text(n)[:ctx.text(n).find("(")].strip()
                yield n.start, n.end, f"{name}2({y}, {x})"


def gen_complement(ctx, rule):
    """E -> x - E for a vector E computed from x itself (P^T P q -> q - P^T P q): the part of x
    that a projection leaves out, where the code kept the other part."""
    want = re.compile(rule["type"])
    for f in ctx.functions:
        vectors = [t for type_, vs in variables(ctx, f).items() if want.search(type_) for t, _ in vs]
        for n in term_positions(ctx):
            if n.function is not f or not want.search(n.type):
                continue
            text = ctx.text(n).strip()
            for x in vectors:
                if x != text and re.search(rf"(?<![\w.]){re.escape(x)}\b", text):
                    yield n.start, n.end, f"{x} - {simple(ctx, n)}"


COORDINATE = re.compile(r"(?<=\[)\s*([0-2])\s*(?=\])|(?<=\()\s*([0-2])\s*(?=\))|(?<=\.)([xyz])(?=\(\))")


def gen_missing_coordinate(ctx, rule):
    """A sum over coordinates that leaves one out (dx[0] * dx[0] + dx[1] * dx[1], a.x() * b.x()
    + a.y() * b.y()): the missing term added, made of the others with its coordinate."""
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if not p or p[0] != "+" or len(p[3]) != 2:
            continue
        parent = operator_parts(ctx, n.parent) if n.parent is not None else None
        if parent and parent[0] == "+":
            continue   # the sum's top node only
        terms, todo = [], [n]
        while todo:
            m = inner(todo.pop())
            q = operator_parts(ctx, m)
            if q and q[0] == "+" and len(q[3]) == 2:
                todo += reversed(q[3])
            else:
                terms.append(ctx.text(m))
        shapes, used = set(), []
        for t in terms:
            found = {next(g for g in c.groups() if g) for c in COORDINATE.finditer(t)}
            if len(found) != 1:
                break
            shapes.add(COORDINATE.sub("{}", t))
            used.append(found.pop())
        else:
            if len(shapes) != 1 or len(set(used)) != len(used):
                continue
            axes = "xyz" if used[0] in "xyz" else "012"
            if not set(used) <= set(axes):
                continue   # x and 0 mixed: not one sum over coordinates
            shape = shapes.pop()
            for c in axes:
                if c not in used:
                    yield n.start, n.end, ctx.text(n) + " + " + shape.replace("{}", c)


def gen_drop_condition_part(ctx, rule):
    """a && b -> a, and -> b (|| alike): a part of a condition that should not be there (a loop
    that stops at the first zero coefficient, a test of one coordinate where the vertex is meant)."""
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and p[0] in ("&&", "||") and len(p[3]) == 2:
            for x in p[3]:
                yield n.start, n.end, ctx.text(x), (n.start, n.end)


DYNAMIC_VECTOR = re.compile(r"^Eigen::Matrix<double, -1, 1(, 0(, -1, 1)?)?>$")


def statements(ctx):
    """The simple statements of the functions (not blocks, loops or ifs themselves)."""
    return [n for n in ctx.nodes if ctx.src.is_statement(n) and not n.kind.endswith("_REF")]


def nodes_in(ctx, stmt):
    """The nodes within a statement's extent."""
    return [n for n in ctx.nodes if stmt.start <= n.start and n.end <= stmt.end]


def coordinate_subscript(ctx, n):
    """(the vector's node, the literal) for v[c] or v(c) of a dynamic-size vector and a literal
    c, else None."""
    if n.kind != "CALL_EXPR" or n.spelling not in ("operator[]", "operator()"):
        return None
    args = call_arguments(ctx, n)
    obj = inner(n.children[0]) if n.children else None
    if len(args) == 1 and inner(args[0]).kind == "INTEGER_LITERAL" and obj is not None and \
            DYNAMIC_VECTOR.match(obj.type):
        return obj, ctx.text(inner(args[0])).strip()
    return None


def whole_vector_splices(ctx, stmt):
    """The splices that make a statement about one coordinate (y.v[0] += dt * f[0] / m[0]) one
    about every coordinate (y.v.array() += dt * f.array() / m.array()), or None when it reads
    no coordinate, reads two different ones, or also indexes with a variable."""
    inside = nodes_in(ctx, stmt)
    subs = [(n, coordinate_subscript(ctx, n)) for n in inside
            if n.kind == "CALL_EXPR" and n.spelling in ("operator[]", "operator()")]
    if not subs or any(c is None and DYNAMIC_VECTOR.match(inner(n.children[0]).type)
                       for n, c in subs if n.children):
        return None
    found = [(n, c) for n, c in subs if c is not None]
    if not found or len({c[1] for _, c in found}) != 1:
        return None
    out = [(n.start, n.end, f"{simple(ctx, c[0])}.array()") for n, c in found]
    taken = [(n.start, n.end) for n, _ in found]
    for n in inside:   # the vectors the statement uses whole: arrays too, to mix with the others
        if n.kind in ("DECL_REF_EXPR", "MEMBER_REF_EXPR") and DYNAMIC_VECTOR.match(n.type) and \
                not any(a <= n.start and n.end <= b for a, b in taken) and \
                not (n.parent is not None and n.parent.kind == "MEMBER_REF_EXPR" and
                     n.parent.type.startswith("<bound")):
            out.append((n.start, n.end, f"{ctx.text(n)}.array()"))
            taken.append((n.start, n.end))
    return sorted(out)


def spliced(ctx, start, end, splices):
    """The text from start to end with the splices (offsets into the file) applied."""
    return splice(ctx.src.text[start:end], [(a - start, b - start, t) for a, b, t in splices])


def gen_whole_vector(ctx, rule):
    """One coordinate where every coordinate was meant (a step that moves only y[0], a force
    divided by the first mass only): each such statement with the whole vectors as arrays, and
    all of a function's such statements at once."""
    for f in ctx.functions:
        found = []
        for stmt in statements(ctx):
            if stmt.function is not f:
                continue
            splices = whole_vector_splices(ctx, stmt)
            if splices:
                found.append((stmt, splices))
                yield stmt.start, stmt.end, spliced(ctx, stmt.start, stmt.end, splices)
        if len(found) > 1:
            first, last = found[0][0], found[-1][0]
            yield (first.start, last.end,
                   spliced(ctx, first.start, last.end, [x for _, sp in found for x in sp]),
                   (first.start, first.end))


def coordinate_name(ctx, f):
    """A name for a loop over the coordinates that f does not use yet."""
    names = {n.spelling for n in ctx.nodes if n.function is f and n.spelling}
    return next(x for x in ("c", "d", "coord", "axis", "cc") if x not in names)


def loop_statements(ctx, f):
    """The statements of f that a loop may wrap (not declarations, not returns)."""
    return [st for st in statements(ctx) if st.function is f and
            st.kind not in ("DECL_STMT", "RETURN_STMT")]


def in_coordinate_loop(ctx, stmt, c, s, splices):
    """(start, end, text): the statement, with the splices, in a loop over the coordinates c."""
    a, b = statement_range(ctx, stmt)
    return a, b, f"for (int {c} = 0; {c} < {s}; ++{c}) " + spliced(ctx, a, b, set(splices))


def gen_coordinate_loop(ctx, rule):
    """A statement that writes one entry per vertex at 3 i where a vertex has three (x, y, z):
    the statement in a loop over the coordinates c, with 3 i + c."""
    s = str(rule.get("stride", 3))
    for f in ctx.functions:
        c = coordinate_name(ctx, f)
        for stmt in loop_statements(ctx, f):
            splices = []
            for n in nodes_in(ctx, stmt):
                p = operator_parts(ctx, n) if is_integer(n) else None
                if p and p[0] == "*" and len(p[3]) == 2 and ctx.text(p[3][0]).strip() == s \
                        and index_position(ctx, n) and not in_sum(ctx, n):
                    splices.append((n.start, n.end, f"{ctx.text(n)} + {c}"))
            if splices:
                yield in_coordinate_loop(ctx, stmt, c, s, splices) + ((stmt.start, stmt.end),)


WRITES = {"emplace_back", "push_back", "Triplet", "insert", "coeffRef"}   # where entries go
SIZED = re.compile(r"^Eigen::(SparseMatrix<|Matrix<double, -1, )")
SIZERS = {"resize", "setZero", "Zero", "conservativeResize"}


def size_splices(ctx, f, s):
    """3 n for each size n given to a dynamic matrix or vector of f (its constructor,
    resize, setZero, Zero), unless already a multiple of s or a literal."""
    out = []
    for n in ctx.nodes:
        if n.function is not f or n.kind != "CALL_EXPR":
            continue
        made = n.parent is not None and n.parent.kind == "VAR_DECL" and SIZED.match(n.type)
        if not (made or n.spelling in SIZERS):
            continue
        for a in call_arguments(ctx, n):
            t = ctx.text(a).strip()
            if is_integer(inner(a)) and inner(a).kind != "INTEGER_LITERAL" and \
                    not t.startswith(f"{s} *"):
                out.append((a.start, a.end, f"{s} * {simple(ctx, a)}"))
    return out


def vertex_index_writes(ctx, stmt):
    """The plain integer variables (i, not 3 i + c) that a statement uses as the row or the
    column of an entry it writes: a triplet's, insert's, coeffRef's or a matrix's A(i, j)."""
    out = []
    for n in nodes_in(ctx, stmt):
        if n.kind != "CALL_EXPR":
            continue
        obj = inner(n.children[0]) if n.children else None
        matrix = n.spelling == "operator()" and obj is not None and assigned(ctx, n) and \
            is_matrix(obj.type)
        if n.spelling not in WRITES and not matrix:
            continue
        args = [inner(a) for a in call_arguments(ctx, n)]
        index = [a for a in args[:2] if a.kind == "DECL_REF_EXPR" and is_integer(a)]
        if len(index) == 2:   # both the row and the column: an entry per vertex pair
            out += index
    return out


def assigned(ctx, n):
    """True when n is the left-hand side of an assignment (A(i, j) = x, A(i, j) += x)."""
    p = outer(n).parent
    parts = operator_parts(ctx, p) if p is not None else None
    return bool(parts and parts[0] in ASSIGN and len(parts[3]) == 2 and
                inner(parts[3][0]).start == n.start and inner(parts[3][0]).end == n.end)


def gen_per_coordinate(ctx, rule):
    """A function that builds a matrix with one row per vertex where a vertex has three
    coordinates: every size n given as 3 n and every entry written at (i, j) written at
    (3 i + c, 3 j + c) in a loop over the coordinates c, in one change."""
    s = str(rule.get("stride", 3))
    for f in ctx.functions:
        sizes = size_splices(ctx, f, s)
        c = coordinate_name(ctx, f)
        wrapped = []
        for stmt in loop_statements(ctx, f):
            index = vertex_index_writes(ctx, stmt)
            if index:
                wrapped.append(in_coordinate_loop(ctx, stmt, c, s, [
                    (n.start, n.end, f"{s} * {ctx.text(n)} + {c}") for n in index]))
        if sizes and wrapped:
            every = sorted(sizes + wrapped)
            start, end = every[0][0], max(x[1] for x in every)
            yield start, end, spliced(ctx, start, end, every), wrapped[0][:2]


def in_sum(ctx, n):
    """True when n is an operand of a sum or a difference."""
    p = outer(n).parent
    pp = operator_parts(ctx, p) if p is not None else None
    return bool(pp and pp[0] in ("+", "-") and len(pp[3]) == 2)


PAIR = re.compile(r"^Eigen::Matrix<double, 2, 1\b")


def gen_one_entry_scaled(ctx, rule):
    """A (q, v) pair multiplied or divided as a whole by a scalar that belongs to one of its
    entries (the velocity row divided by the mass, the position row left alone): the factor
    on one entry, then on the other."""
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if not p or p[0] not in ("*", "/") or len(p[3]) != 2:
            continue
        x, y = p[3]
        method = "cwiseQuotient" if p[0] == "/" else "cwiseProduct"
        for pair, factor in ([(x, y)] if p[0] == "/" else [(x, y), (y, x)]):
            if PAIR.match(inner(pair).type) and is_scalar(inner(factor)):
                t = ctx.text(factor)
                for entries in (f"1, {t}", f"{t}, 1"):
                    yield n.start, n.end, f"{simple(ctx, pair)}.{method}(Eigen::Vector2d({entries}))"


SUBSCRIPT_01 = re.compile(r"(?<=[\[(])\s*([01])\s*(?=[\])])")


def gen_state_order(ctx, rule):
    """A pair built from y[0] and y[1] the other way round (the state read as (q, v) where it
    is (v, q)): the two entries swapped and each y[0] <-> y[1]."""
    for args in argument_lists(ctx):
        if len(args) != 2 or args[0].type != args[1].type:
            continue
        x, y = (ctx.text(a) for a in args)
        if not (SUBSCRIPT_01.search(x) and SUBSCRIPT_01.search(y)):
            continue
        flip = lambda t: SUBSCRIPT_01.sub(lambda m: "1" if m.group(1) == "0" else "0", t)
        between = ctx.src.text[args[0].end:args[1].start]
        yield args[0].start, args[1].end, flip(y) + between + flip(x)


def gen_unread_parameter(ctx, rule):
    """A parameter the function never reads, used where the formula has it: added to or taken
    from a value of its type (+ b), or, a matrix, applied to one (P x, P^T x, x - P^T P x).
    An unnamed parameter gets its header's name."""
    for f in ctx.functions:
        if not f.header_declared:
            continue
        for i, name, contract in ctx.src.unread_parameters(f):
            b, type_ = name or contract, f.params[i][1]
            if not b or not FLOATISH.search(type_):
                continue
            declarator = f.arguments[i].extent.end.offset
            for n in term_positions(ctx):
                if n.function is not f or n.start < declarator:
                    continue
                t = simple(ctx, n)
                if is_matrix(type_):
                    made = [f"{b} * {t}", f"{b}.transpose() * {t}",
                            f"{t} - {b}.transpose() * ({b} * {t})"]
                else:
                    made = [f"{t} + {b}", f"{t} - {b}"]
                for m in made:
                    if name:
                        yield n.start, n.end, m, None, {"name": b}
                    else:   # name the parameter too: one splice from its declarator on
                        yield (declarator, n.end, " " + b + ctx.src.text[declarator:n.start] + m,
                               (n.start, n.end), {"name": b})


def gen_drop_operand(ctx, rule):
    """a op b -> a, and -> b too when op is the first of `ops` (+ or *, which commute): a
    term or a factor too many."""
    commutes, other = rule["ops"]
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and p[0] in (commutes, other) and len(p[3]) == 2:
            x, y = p[3]
            whole = is_scalar(inner(n))
            if is_scalar(inner(x)) == whole:   # a scalar left where a vector was cannot compile
                yield n.start, n.end, ctx.text(x)
            if p[0] == commutes and is_scalar(inner(y)) == whole:
                yield n.start, n.end, ctx.text(y)


def variables(ctx, f):
    if f.name not in ctx.cache:
        ctx.cache[f.name] = find_variables(ctx, f)
    return ctx.cache[f.name]


def find_variables(ctx, f):
    """{type: [(text, first offset, is parameter-based)]} of the variables a function uses or
    could use: its parameters and locals, the members it reads, and the fields of its
    parameters of the workbook's own record types."""
    out = {}

    def add(text, type_, offset):
        if not type_:
            return
        lst = out.setdefault(type_, [])
        if all(t != text for t, _ in lst):
            lst.append((text, offset))
    for name, type_ in f.params:
        if name:
            add(name, type_, f.start)
    for n in ctx.nodes:
        if n.function is not f:
            continue
        if n.kind == "VAR_DECL" and n.spelling:
            add(n.spelling, n.type, n.end)
        elif n.kind == "MEMBER_REF_EXPR" and n.children and inner(n.children[0]).kind == "DECL_REF_EXPR":
            t = ctx.text(n)
            if re.fullmatch(r"\w+\s*(\.|->)\s*\w+", t) and not n.type.startswith("<bound"):
                add(re.sub(r"\s+", "", t), n.type, f.start)
    for param, type_ in f.params:
        for field_name, field_type in record_fields(ctx, f, param):
            add(f"{param}.{field_name}", field_type, f.start)
    return out


def record_fields(ctx, f, param):
    """The data members of a parameter's type when it is one of the workbook's own structs."""
    from .source import canonical
    cur = next((a for a in f.arguments if a.spelling == param), None)
    if cur is None:
        return []
    t = cur.type.get_canonical()
    if t.kind.name in ("LVALUEREFERENCE", "RVALUEREFERENCE"):
        t = t.get_pointee()
    decl = t.get_declaration()
    loc = decl.location.file.name if decl.location.file else ""
    if "/chapters/" not in loc:
        return []
    return [(c.spelling, canonical(c.type)) for c in decl.get_children()
            if c.kind.name == "FIELD_DECL"]


def names_in_scope(ctx):
    return {f.name: {t for lst in variables(ctx, f).values() for t, _ in lst} for f in ctx.functions}


def gen_swap_variable(ctx, rule):
    for f in ctx.functions:
        vars_ = variables(ctx, f)
        for n in ctx.nodes:
            if n.function is not f:
                continue
            if n.kind == "DECL_REF_EXPR":
                ref = n.cursor.referenced
                if ref is None or ref.kind.name not in ("VAR_DECL", "PARM_DECL"):
                    continue
            elif n.kind == "MEMBER_REF_EXPR":
                if not (n.children and inner(n.children[0]).kind == "DECL_REF_EXPR"):
                    continue
            else:
                continue
            here = re.sub(r"\s+", "", ctx.text(n))
            base = here.split(".")[0].split("->")[0]
            if is_declared_here(ctx, n) or own_loop_header(ctx, n):
                continue
            for text, offset in vars_.get(n.type, []):
                if text == here or offset > n.start:
                    continue
                if text.split(".")[0] == base and "." not in here and "." in text:
                    continue   # y -> y.q changes the type; not the slip
                yield n.start, n.end, text


def own_loop_header(ctx, n):
    """True for a for loop's own variable in its condition or increment (c < 3, ++c of
    for (int c = 0; ...)): another variable there makes a loop that never ends."""
    for loop in ctx.nodes:
        if loop.kind == "FOR_STMT" and loop.start < n.start < loop.end and loop.children:
            init, rest = loop.children[0], loop.children[1:-1]
            if n.spelling in declared_names(ctx, init) and \
                    any(c.start <= n.start and n.end <= c.end for c in rest):
                return True
    return False


def is_declared_here(ctx, n):
    p = n.parent
    return p is not None and p.kind == "VAR_DECL" and p.start == n.start


def gen_loop_bound(ctx, rule):
    for n in ctx.nodes:
        if n.kind != "FOR_STMT":
            continue
        for c in n.children:
            p = operator_parts(ctx, c)
            if p and p[0] in ("<", "<=", ">", ">=") and len(p[3]) == 2:
                bound = p[3][1]
                t = simple(ctx, bound)
                yield bound.start, bound.end, f"{t} - 1"
                yield bound.start, bound.end, f"{t} + 1"
                break


def gen_index_stride(ctx, rule):
    s = str(rule.get("stride", 3))
    for n in ctx.exprs():
        n = inner(n)
        if not is_integer(n):
            continue
        p = operator_parts(ctx, n)
        if p and p[0] == "*" and len(p[3]) == 2:
            x, y = p[3]
            if ctx.text(x).strip() == s:
                yield n.start, n.end, ctx.text(y)
            elif ctx.text(y).strip() == s:
                yield n.start, n.end, ctx.text(x)
        elif p and p[0] == "+" and len(p[3]) == 2:
            for x, y in (p[3], p[3][::-1]):   # s * a + b -> a + s * b, either order
                px = operator_parts(ctx, inner(x))
                if px and px[0] == "*" and len(px[3]) == 2 and ctx.text(px[3][0]).strip() == s:
                    yield n.start, n.end, f"{ctx.text(px[3][1])} + {s} * {simple(ctx, y)}"
        elif n.kind in ("DECL_REF_EXPR", "ARRAY_SUBSCRIPT_EXPR") and index_position(ctx, n):
            yield n.start, n.end, f"{s} * {ctx.text(n)}"


def index_position(ctx, n):
    """True when n is an argument of a call or a subscript (where an index goes), or a term
    of a sum that is."""
    p = outer(n).parent
    if in_sum(ctx, n):
        p = outer(p).parent
    return p is not None and (p.kind == "CALL_EXPR" or p.kind == "ARRAY_SUBSCRIPT_EXPR") and \
        not (operator_parts(ctx, p) and operator_parts(ctx, p)[0] in ARITH)


def gen_swap_method(ctx, rule):
    a, b = rule["names"]
    for n in ctx.nodes:
        if n.kind == "MEMBER_REF_EXPR" and n.spelling in (a, b):
            toks = ctx.src.tokens_in(n.start, n.end)
            name = [t for t in toks if t[2] == n.spelling]
            if name:
                t = name[-1]
                yield t[0], t[1], b if n.spelling == a else a, (n.start, n.end)


def gen_drop_method(ctx, rule):
    for n in ctx.nodes:
        if n.kind == "CALL_EXPR" and n.spelling in rule["names"] and n.children:
            m = inner(n.children[0])
            if m.kind == "MEMBER_REF_EXPR" and m.children:
                obj = m.children[0]
                yield n.start, n.end, ctx.text(obj)


def gen_add_transpose(ctx, rule):
    for n in ctx.exprs():
        p = operator_parts(ctx, n)
        if p and p[0] == "*" and len(p[3]) == 2:
            for x in p[3]:
                i = inner(x)
                if i.kind == "DECL_REF_EXPR" and is_matrix(i.type):
                    yield x.start, x.end, f"{ctx.text(x)}.transpose()"


def statement_range(ctx, s):
    end = s.end
    tok = ctx.src.token_at_or_after(end)
    if tok and tok[2] == ";" and ctx.src.text[end:tok[0]].strip() == "":
        end = tok[1]
    return s.start, end


def declared_names(ctx, s):
    return {n.spelling for n in ctx.nodes if n.kind == "VAR_DECL" and s.start <= n.start < s.end}


def used_names(ctx, s):
    return {n.spelling for n in ctx.nodes if n.kind == "DECL_REF_EXPR" and s.start <= n.start < s.end}


def inert(statement):
    """A call that changes no result (v.reserve(n)): moving or dropping it changes nothing."""
    return statement.kind == "CALL_EXPR" and statement.spelling in INERT_CALLS


def gen_swap_statements(ctx, rule):
    for n in ctx.nodes:
        if n.kind != "COMPOUND_STMT":
            continue
        stmts = n.children
        for a, b in zip(stmts, stmts[1:]):
            if a.kind == "RETURN_STMT" or b.kind == "RETURN_STMT" or inert(a) or inert(b):
                continue
            if declared_names(ctx, a) & used_names(ctx, b) or declared_names(ctx, b) & used_names(ctx, a):
                continue
            ra, rb = statement_range(ctx, a), statement_range(ctx, b)
            ta, tb = ctx.src.text[ra[0]:ra[1]], ctx.src.text[rb[0]:rb[1]]
            yield ra[0], rb[1], tb + ctx.src.text[ra[1]:rb[0]] + ta


def gen_move_statement(ctx, rule):
    """A statement moved over two or more of its neighbours (a step done at the wrong time:
    the drift before the kick, the force after the move)."""
    for n in ctx.nodes:
        if n.kind != "COMPOUND_STMT":
            continue
        stmts = [s for s in n.children]
        for i, a in enumerate(stmts):
            if a.kind in ("RETURN_STMT", "DECL_STMT") or inert(a):
                continue
            ra = statement_range(ctx, a)
            for j, b in enumerate(stmts):
                if abs(i - j) < 2 or b.kind == "RETURN_STMT" or (j > i and any(
                        x.kind == "RETURN_STMT" for x in stmts[i + 1:j + 1])):
                    continue
                between = stmts[j:i] if j < i else stmts[i + 1:j + 1]
                if any(declared_names(ctx, x) & used_names(ctx, a) for x in between):
                    continue
                rb = statement_range(ctx, b)
                ta = ctx.src.text[ra[0]:ra[1]]
                indent = ctx.src.text[ctx.src.text.rfind("\n", 0, ra[0]) + 1:ra[0]]
                if j < i:   # a moves before b
                    yield rb[0], ra[1], ta + "\n" + indent + ctx.src.text[rb[0]:ra[0]].rstrip()
                else:       # a moves after b
                    yield ra[0], rb[1], ctx.src.text[ra[1]:rb[1]].lstrip() + "\n" + indent + ta


def gen_drop_statement(ctx, rule):
    for n in ctx.nodes:
        if n.kind != "COMPOUND_STMT":
            continue
        for s in n.children:
            if s.kind in ("DECL_STMT", "RETURN_STMT", "NULL_STMT") or inert(s):
                continue
            a, b = statement_range(ctx, s)
            yield a, b, ""


def gen_drop_static(ctx, rule):
    for n in ctx.nodes:
        if n.kind == "VAR_DECL":
            toks = ctx.src.tokens_in(n.start, n.end)
            before = ctx.src.tokens_in(max(0, n.start - 40), n.start)
            for t in (toks[:2] + before[-2:]):
                if t[2] == "static":
                    end = t[1]
                    while end < len(ctx.src.text) and ctx.src.text[end] == " ":
                        end += 1
                    yield t[0], end, ""
                    break


GENERATORS = {
    "drop_unary": gen_drop_unary, "negate": gen_negate, "negate_condition": gen_negate_condition,
    "swap_operator": gen_swap_operator, "swap_operands": gen_swap_operands,
    "swap_arguments": gen_swap_arguments, "literal": gen_literal,
    "integer_division": gen_integer_division, "integer_type": gen_integer_type,
    "insert_factor": gen_insert_factor, "insert_variable_factor": gen_insert_variable_factor,
    "drop_operand": gen_drop_operand, "wrap": gen_wrap, "drop_abs": gen_drop_abs,
    "missing_coordinate": gen_missing_coordinate, "atan2": gen_atan2, "complement": gen_complement,
    "swap_variable": gen_swap_variable, "loop_bound": gen_loop_bound,
    "index_stride": gen_index_stride, "swap_method": gen_swap_method,
    "drop_method": gen_drop_method, "add_transpose": gen_add_transpose,
    "swap_statements": gen_swap_statements, "move_statement": gen_move_statement,
    "drop_statement": gen_drop_statement, "drop_static": gen_drop_static,
    "drop_condition_part": gen_drop_condition_part, "whole_vector": gen_whole_vector,
    "coordinate_loop": gen_coordinate_loop, "state_order": gen_state_order,
    "unread_parameter": gen_unread_parameter, "per_coordinate": gen_per_coordinate,
    "one_entry_scaled": gen_one_entry_scaled,
}
