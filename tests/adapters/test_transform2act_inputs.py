"""from_t2a and NodeMap on malformed Transform2Act input: every one a clear error naming the argument, never a hang,
a bare int()/IndexError or a silent wrong design (issue 29, items 2 and 7)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st

import symdesign as sd
from symdesign.adapters.transform2act import AttributeLayout, NodeMap, from_t2a

G = sd.Dihedral(4, layout="cross")
LAYOUT = AttributeLayout((2, 3, 4), (0, 1))
NAMES = ["0", "1", "11", "2", "3", "4"]
ROWS = np.tile(np.array([[0.1, 0.1, 0.05, 0.1, 150.0]]), (6, 1))


@pytest.mark.parametrize(("kwargs", "error", "match"), [
    ({"states": [[0, 1, 2, 3, 4, -1]], "kind": "body_ind"}, ValueError, r"states\[0\] has body_ind -1 at body 5"),
    ({"states": [[0, 1, 2, 3, 4]], "kind": "body_ind", "index_base": 0}, ValueError, "index_base must be an int in"),
    ({"states": [[0, 1, 2, 3, 4]], "kind": "body_ind", "index_base": 1}, ValueError, "index_base must be an int in"),
    ({"states": [[0, 1, 2, 3, 4]], "kind": "body_ind", "index_base": 11}, ValueError, "index_base"),
    ({"states": [[0, 1, 2, 3, 4]], "kind": "body_ind", "index_base": 2.5}, TypeError, "index_base must be an int"),
    ({"states": [[0, 1, 2, 3, 4]], "kind": "body_ind", "index_base": True}, TypeError, "index_base"),
    ({"states": [[0, 1, 2, 3, 4, 1.9]], "kind": "body_ind"}, ValueError, r"states\[0\] must hold integers, got 1.9"),
    ({"states": [[0, 1, 2, 3, np.nan]], "kind": "body_ind"}, ValueError, r"states\[0\] must hold integers, got NaN"),
    ({"states": [[0, 1, 2, 3, np.inf]], "kind": "body_ind"}, ValueError, r"states\[0\].*NaN or inf"),
    ({"states": [np.array([True, False])], "kind": "body_ind"}, TypeError, r"states\[0\] must hold integers, got bool"),
    ({"states": [["0", "1", "1", "2", "3", "4"]], "check": False}, ValueError,
     r"states\[0\] has two bodies.*duplicate"),
    ({"states": [[-1, True, 0, 0, 0]], "kind": "parents"}, TypeError, r"states\[0\]\[1\] is a bool"),
    ({"states": [[-1, "0", 0, 0, 0]], "kind": "parents"}, TypeError, r"states\[0\]\[1\] is a str"),
    ({"states": [["0", 1, 2, 3, 4]]}, TypeError, r"states\[0\] must hold body names as str"),
    ({"states": [NAMES], "attributes": [np.vstack([ROWS, ROWS[:1]])], "layout": LAYOUT}, ValueError,
     r"attributes\[0\] must have shape \(6, 5\).*got \(7, 5\)"),
    ({"states": [NAMES], "attributes": [np.hstack([ROWS, ROWS[:, :1]])], "layout": LAYOUT}, ValueError,
     r"attributes\[0\] must have shape \(6, 5\).*got \(6, 6\)"),
    ({"states": [NAMES], "attributes": [ROWS[:4]], "layout": LAYOUT}, ValueError, r"attributes\[0\] must have shape"),
    ({"states": [NAMES], "attributes": [ROWS.astype(complex)], "layout": LAYOUT}, TypeError,
     r"attributes\[0\] must hold real numbers, got complex"),
    ({"states": [NAMES], "attributes": [np.where(ROWS > 1, np.nan, ROWS)], "layout": LAYOUT}, ValueError,
     r"attributes\[0\] holds NaN or inf"),
    ({"states": [NAMES], "attributes": [ROWS]}, ValueError, "attributes needs a layout"),
    ({"states": [NAMES, NAMES], "attributes": [ROWS], "layout": LAYOUT}, ValueError, "one array per state: 1 for 2"),
    ({"states": [NAMES], "layout": (2, 3)}, TypeError, "layout must be an AttributeLayout"),
    ({"states": [NAMES], "group": 4}, TypeError, "group must be a Dihedral"),
    ({"states": [NAMES], "kind": "bodies"}, ValueError, "kind must be"),
    ({"states": "01234"}, TypeError, "states must be a sequence"),
    ({"states": [[]]}, ValueError, r"states\[0\] has no bodies"),
    ({"states": [["0", "1", "2", "3", "5"]]}, ValueError, r"states\[0\] body 4 \('5'\) is on leg 5 but the group"),
    ({"states": [["0", "1", "2", "3", "4", "31"]]}, ValueError, r"states\[0\] has a body at address \(0, 2\)"),
    ({"states": [["1", "2"]]}, ValueError, r"states\[0\] must start with the torso"),
    ({"states": [NAMES], "check": "yes"}, TypeError, "check must be a bool"),
])
def test_malformed_input_is_a_clear_error(kwargs, error, match):
    kwargs = {"group": G, **kwargs}
    with pytest.raises(error, match=match):
        from_t2a(kwargs.pop("states"), kwargs.pop("group"), **kwargs)


def test_negative_index_and_small_base_do_not_hang():
    """divmod(-1, 5) == (-1, 4) looped forever before; base 1 never shrank, base 0 divided by zero."""
    for base in (-3, 0, 1):
        with pytest.raises(ValueError, match="index_base"):
            from_t2a([[0, 1, 2, 3, 4]], G, kind="body_ind", index_base=base)
    with pytest.raises(ValueError, match="body_ind -1"):
        from_t2a([np.array([0, 1, 2, 3, 4, -1])], G, kind="body_ind")


def test_body_ind_as_a_tensor_and_integral_floats():
    designs, nm = from_t2a([torch.tensor([0, 1, 6, 2, 3, 4])], G, kind="body_ind")  # BodyGen's tensor
    assert designs[0].nodes[-1] == (0, 0) and nm.rows.tolist() == [1, 3, 4, 5, 2]
    assert from_t2a([np.array([0.0, 1, 2, 3, 4])], G, kind="body_ind")[0][0].nodes == ((0,), (1,), (2,), (3,))


def test_designs_carry_their_group():
    """stabilizer() of a cross-layout design is its own group's H_{1,0}, not the plus layout's H_1."""
    rows = np.zeros((5, 5))
    rows[1:, :2] = [[1, 1], [-1, 1], [-1, -1], [1, -1]]   # legs between the axes
    (D,), _ = from_t2a([["0", "1", "2", "3", "4"]], G, attributes=[rows], layout=LAYOUT)
    assert D.group is G and D.copy().group is G
    assert sd.stabilizer(D).name == sd.stabilizer(D, group=G).name == G.whole.name
    assert sd.stabilizer(D, layout="cross").name == G.whole.name
    D.group = None
    assert sd.stabilizer(D).name != G.whole.name            # the plus layout's M(g) do not fit these offsets
    D.group = G
    with pytest.raises(ValueError, match=r"design's group \(design.group\) is Dih_4 \(cross layout\)"):
        sd.is_symmetric(D, sd.Dihedral(4).whole)
    assert sd.is_symmetric(D, G.whole)


@pytest.mark.parametrize(("args", "error", "match"), [
    (([0.5, 1.7], 3), ValueError, "rows must hold integers, got 0.5"),
    (([0, np.nan], 3), ValueError, "rows must hold integers, got NaN"),
    (([0, 1], True), TypeError, "num_rows must be an int"),
    (([0, 3], 3), ValueError, r"rows must lie in \[0, 3\)"),
    (([1, 1], 3), ValueError, "at most once"),
    (([[0, 1]], 3), ValueError, "rows must be one-dimensional"),
    ((["0", "1"], 3), TypeError, r"rows\[0\] is a str \('0'\), not an integer"),
    (([True, False], 3), TypeError, r"rows\[0\] is a bool"),
    ((np.array(["0", "1"]), 3), TypeError, "rows must hold integers, got text"),
])
def test_node_map_errors(args, error, match):
    with pytest.raises(error, match=match):
        NodeMap(*args)


_ARGUMENTS = ("states", "group", "kind", "index_base", "attributes", "layout", "check")
_junk = st.one_of(st.integers(-3, 40), st.floats(allow_nan=True, allow_infinity=True), st.booleans(),
                  st.sampled_from(["0", "1", "11", "21", "2", "3", "4", "5", "10", "", "x"]), st.none(),
                  st.complex_numbers(max_magnitude=2))


@given(
    states=st.one_of(
        st.lists(st.lists(_junk, max_size=8), max_size=3),
        st.lists(st.lists(st.sampled_from(["0", "1", "11", "21", "2", "3", "4", "12"]), max_size=8), max_size=3),
        st.lists(st.lists(st.integers(-2, 40), max_size=8), max_size=3),
        st.text(max_size=3), st.integers()),
    group=st.sampled_from([G, sd.Dihedral(4), sd.Dihedral(3), sd.Dihedral(2), 4, None, "Dih_4"]),
    kind=st.sampled_from(["names", "body_ind", "parents", "bodies", 3]),
    index_base=st.one_of(st.integers(-2, 12), st.floats(0, 12), st.booleans()),
    attributes=st.one_of(st.none(), st.lists(st.one_of(
        st.builds(np.zeros, st.tuples(st.integers(0, 9), st.integers(0, 7))),
        st.builds(lambda n: np.full((n, 5), np.nan), st.integers(0, 9)),
        st.builds(lambda n: np.ones((n, 5), dtype=complex), st.integers(0, 9)),
        st.just("rows")), max_size=3)),
    layout=st.sampled_from([None, LAYOUT, AttributeLayout(vector=(0, 1)), (2, 3)]),
    check=st.sampled_from([True, False, "yes", 1]),
)
def test_any_input_works_or_names_the_bad_argument(states, group, kind, index_base, attributes, layout, check):
    try:
        designs, nm = from_t2a(states, group, kind=kind, index_base=index_base, attributes=attributes, layout=layout,
                               check=check)
    except (ValueError, TypeError) as err:
        assert any(name in str(err) for name in _ARGUMENTS), f"the error names no argument: {err!r}"
        return
    assert len(designs) == len(states)
    assert len(nm) == sum(len(D) for D in designs) and nm.num_rows == sum(len(s) for s in states)
    assert len(set(nm.rows.tolist())) == len(nm)
    for D, s in zip(designs, states):
        assert len(D) == len(s) - 1 and D.group is group      # every body but the torso is a design node
