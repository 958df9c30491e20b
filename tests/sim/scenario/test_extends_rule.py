"""Where ``extends:`` may reach: the scenario's folder tree and the packaged scenarios only."""

import os

import pytest

from scenarios import DIR
from sim.scenario.loading import load_scenario_file
from stereo.errors import ConfigError

SECRET = "secret: do not echo me\n"


@pytest.fixture
def tree(tmp_path):
    """tmp_path/secret.yaml outside; tmp_path/tree/ holds the scenarios."""
    (tmp_path / "secret.yaml").write_text(SECRET)
    (tmp_path / "tree").mkdir()
    return tmp_path / "tree"


def refused(path, *patterns):
    with pytest.raises(ConfigError) as err:
        load_scenario_file(path)
    text = str(err.value)
    assert "do not echo me" not in text
    for pattern in patterns:
        assert pattern in text, text
    return text


def test_a_base_beside_below_or_up_within_the_tree_is_read(tree):
    (tree / "common").mkdir()
    (tree / "rooms").mkdir()
    (tree / "common" / "room.yaml").write_text("rig: {baseline: 0.2}\n")
    (tree / "rooms" / "a.yaml").write_text("extends: ../common/room.yaml\nseed: 3\n")
    (tree / "top.yaml").write_text("extends: rooms/a.yaml\n")
    spec = load_scenario_file(tree / "top.yaml")  # the tree is top.yaml's folder
    assert spec.rig.baseline == 0.2 and spec.seed == 3
    # loaded on its own, rooms/a.yaml's tree is rooms/: common/ is outside it
    refused(tree / "rooms" / "a.yaml", "extends: '../common/room.yaml'", "outside")


def test_a_base_not_beside_the_file_is_a_packaged_scenario(tree):
    (tree / "mine.yaml").write_text("extends: box_2m.yaml\nseed: 7\n")
    spec = load_scenario_file(tree / "mine.yaml")
    packaged = load_scenario_file(DIR / "box_2m.yaml")
    assert spec.seed == 7 and spec.obstacles == packaged.obstacles and spec.name == "mine"
    (tree / "box_2m.yaml").write_text("obstacles: []\n")  # one beside the file wins
    assert load_scenario_file(tree / "mine.yaml").obstacles == []


@pytest.mark.parametrize("target", [
    "{outside}/secret.yaml",                   # absolute, outside
    "../secret.yaml",                          # .. out of the tree
    "../../../../../../../../../../etc/passwd",  # .. to a system file
    "/etc/passwd",
    "../missing.yaml",                         # outside, whether or not it exists
    f"{DIR}/../pyproject.toml",                # out of the packaged scenarios too
])
def test_a_base_outside_both_is_refused_naming_the_file_and_value(tree, target):
    target = target.format(outside=tree.parent)
    (tree / "s.yaml").write_text(f"extends: {target}\n")
    refused(tree / "s.yaml", f"{tree / 's.yaml'}: extends: {target!r}", "outside")


def test_an_absolute_path_inside_the_tree_or_the_package_is_allowed(tree):
    (tree / "base.yaml").write_text("seed: 5\n")
    (tree / "s.yaml").write_text(f"extends: {tree / 'base.yaml'}\n")
    assert load_scenario_file(tree / "s.yaml").seed == 5
    (tree / "p.yaml").write_text(f"extends: {DIR / 'base.yaml'}\n")
    assert load_scenario_file(tree / "p.yaml").rig == load_scenario_file(DIR / "base.yaml").rig


def test_symlinks_escaping_the_tree_are_refused(tree):
    os.symlink(tree.parent / "secret.yaml", tree / "base.yaml")
    (tree / "s.yaml").write_text("extends: base.yaml\n")
    refused(tree / "s.yaml", "extends: 'base.yaml'", "outside")
    os.symlink(tree.parent, tree / "up")  # a linked folder leading out
    (tree / "t.yaml").write_text("extends: up/secret.yaml\n")
    refused(tree / "t.yaml", "extends: 'up/secret.yaml'", "outside")
    # a link within the tree is followed
    (tree / "real.yaml").write_text("seed: 11\n")
    os.symlink(tree / "real.yaml", tree / "alias.yaml")
    (tree / "u.yaml").write_text("extends: alias.yaml\n")
    assert load_scenario_file(tree / "u.yaml").seed == 11


def test_a_chain_step_cannot_leave_the_roots(tree):
    """Each step of a chain is held to the same roots: the top file's tree and the package."""
    (tree / "sub").mkdir()
    (tree / "sub" / "mid.yaml").write_text("extends: ../../secret.yaml\n")
    (tree / "top.yaml").write_text("extends: sub/mid.yaml\n")
    refused(tree / "top.yaml", "mid.yaml: extends: '../../secret.yaml'", "outside")


def test_a_list_of_bases_merges_in_order_under_the_file(tree):
    (tree / "a.yaml").write_text("lighting: {ambient: 0.1}\nepisode: {time_limit: 10}\n")
    (tree / "b.yaml").write_text("lighting: {ambient: 0.2}\n")
    (tree / "s.yaml").write_text("extends: [a.yaml, b.yaml]\nepisode: {time_limit: 20}\n")
    spec = load_scenario_file(tree / "s.yaml")
    assert spec.name == "s" and spec.lighting.ambient == 0.2 and spec.episode.time_limit == 20
    (tree / "s.yaml").write_text("extends: [b.yaml, a.yaml]\n")
    assert load_scenario_file(tree / "s.yaml").lighting.ambient == 0.1


@pytest.mark.parametrize("value", ["", "  ", 3, [1], [], ["", "a.yaml"], {"a": 1}, None])
def test_extends_must_be_a_file_name(tree, value):
    import yaml

    (tree / "s.yaml").write_text(yaml.safe_dump({"extends": value}))
    if value is None:  # extends: null is no base
        assert load_scenario_file(tree / "s.yaml").name == "s"
    else:
        refused(tree / "s.yaml", "extends: expected a file name")


def test_every_packaged_scenario_still_loads():
    for path in sorted(DIR.glob("*.yaml")):
        assert load_scenario_file(path).name == path.stem
