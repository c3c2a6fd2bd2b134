"""docs/transform2act.md runs as printed, against policies, an environment and agents of our own in Transform2Act's
and BodyGen's exact shapes (``t2a_shapes``), registered under the projects' module names; every design it samples
is symmetric at its point and each update's first PPO ratio is 1."""

from __future__ import annotations

import re
from pathlib import Path

import t2a_shapes
import torch

from symdesign.adapters.transform2act import AttributeLayout, check_symmetric, from_t2a

PAGE = Path(__file__).resolve().parents[2] / "docs" / "transform2act.md"
LAYOUT = AttributeLayout((2, 3, 4), (0, 1))


def test_the_page_runs_as_printed(monkeypatch):
    t2a_shapes.install(monkeypatch)
    blocks = re.findall(r"^```python\n(.*?)^```", PAGE.read_text(), flags=re.S | re.M)
    assert len(blocks) == 3, "the drop-in, the conditioned policy and BodyGen"
    namespace: dict = {"__name__": "transform2act_page"}
    try:
        for block in blocks:
            exec(compile(block, str(PAGE), "exec"), namespace)  # noqa: S102 - the page's own code
    finally:
        torch.set_default_dtype(torch.float32)
    agents = {name: namespace[name] for name in ("agent", "conditioned", "bodygen", "reconfig")}
    for name, agent in agents.items():
        G = agent.search.space.group
        assert len(agent.sampled) >= 20, name
        sizes = set()
        for names, rows, point in agent.sampled:
            designs, _ = from_t2a([names], G, attributes=[rows], layout=LAYOUT)
            check_symmetric(designs, point)  # raises unless the design is symmetric at the point it was sampled at
            sizes.add(len(names))
        assert len(sizes) > 1, f"{name}: the skeleton steps changed the designs"
        assert len(agent.first_ratio_error) == 2 and max(agent.first_ratio_error) < 1e-9, agent.first_ratio_error
        assert len({point for _, _, point in agent.sampled}) >= 2, f"{name}: the policy followed the search"
    assert agents["conditioned"].policy_net.condition
    assert [s.name for s in agents["reconfig"].policy_net.stages][2] == "reconfig"
