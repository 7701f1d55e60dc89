"""scripts/check-module-graph: it finds a circle planted in a fixture crate (through `use`,
`super::`, a re-export and an inline path), names its files, exits 1; it passes an acyclic crate
whose children import their parent's re-exports and whose tests `use super::*`."""

import subprocess
import sys
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[2]
SCRIPT = REPOSITORY / "scripts" / "check-module-graph"


def write_crate(root: Path, files: dict) -> Path:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return root


def run(*directories):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, directories)], capture_output=True, text=True)


ACYCLIC = {
    "lib.rs": "//! Root: `crate::plant::Plant` in a comment is no import.\nmod plant;\nmod units;\npub use plant::Plant;\n",
    "plant.rs": "pub struct Plant;\nconst TEXT: &str = \"crate::units::Unit\";\n",
    "units/mod.rs": "mod hand;\npub use hand::Unit;\n",
    "units/hand.rs": (
        "use crate::Plant;\npub struct Unit(Plant);\n"
        "#[cfg(test)]\nmod tests {\n    use super::*;\n    fn make() -> Unit { Unit(crate::plant::Plant) }\n}\n"
    ),
}


def test_an_acyclic_crate_passes(tmp_path):
    crate = write_crate(tmp_path / "acyclic", ACYCLIC)
    result = run(crate)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "4 files, no import circle" in result.stdout


def test_a_planted_circle_is_reported_with_its_files(tmp_path):
    planted = dict(ACYCLIC)
    # plant.rs reaches units/hand.rs through the re-export in units/mod.rs (inline path, no `use`),
    # closing plant.rs -> units/hand.rs -> plant.rs.
    planted["plant.rs"] = "pub struct Plant;\nfn unit() -> crate::units::Unit { todo!() }\n"
    crate = write_crate(tmp_path / "planted", planted)
    result = run(crate)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "import circle of 2 files" in result.stdout
    circle = result.stdout.split("import circle of 2 files:")[1]
    assert "plant.rs -> units/hand.rs (`crate::units::Unit`)" in circle
    assert "units/hand.rs -> plant.rs" in circle
    assert "lib.rs ->" not in circle and "units/mod.rs ->" not in circle


def test_a_circle_through_super_and_use_groups_names_three_files(tmp_path):
    crate = write_crate(
        tmp_path / "three",
        {
            "main.rs": "mod a;\nmod b;\nmod c;\n",
            "a.rs": "use crate::{b::{self, Bee}};\npub struct Ay;\n",
            "b.rs": "pub struct Bee;\nfn see() { super::c::sea(); }\n",
            "c.rs": "use super::a::Ay as Renamed;\npub fn sea() {}\n",
        },
    )
    result = run(crate)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "main.rs: import circle of 3 files:" in result.stdout
    for line in ["a.rs -> b.rs", "b.rs -> c.rs (`super::c::sea`)", "c.rs -> a.rs (`super::a::Ay`)"]:
        assert line in result.stdout
    # The crate root named as a file checks that root alone, with the same result.
    by_root = run(crate / "main.rs")
    assert by_root.returncode == 1 and by_root.stdout == result.stdout


def test_a_missing_module_file_and_a_missing_directory_are_errors(tmp_path):
    crate = write_crate(tmp_path / "missing", {"lib.rs": "mod gone;\n"})
    result = run(crate)
    assert result.returncode == 1 and "no file for `mod gone;`" in result.stdout
    assert run(tmp_path / "nowhere").returncode == 2
