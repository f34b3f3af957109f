"""The Python module against the command line: the same walk, byte for byte, and the same errors."""
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
import pytest

import fuzzygait

SOURCE = pathlib.Path(os.environ.get("FUZZYGAIT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("FUZZYGAIT_CLI", str(SOURCE / "build" / "apps" / "cli" / "fuzzygait"))


def cli_walk(arguments, folder):
    subprocess.run([CLI, "walk", *arguments, "--out", str(folder)], check=True, capture_output=True)
    return {name: (folder / name).read_text() for name in ("motion.csv", "motion3d.csv", "motion.bvh", "metrics.json")}


@pytest.mark.parametrize("terrain", ["flat", "stairs:0.17:0.28:4", "slope:-8"])
def test_walk_equals_the_command_lines_files(terrain, tmp_path):
    files = cli_walk(["--terrain", terrain, "--steps", "6", "--height", "1.6", "--speed", "1.2"], tmp_path)
    w = fuzzygait.walk(terrain=terrain, steps=6, height=1.6, speed=1.2)
    assert w.motion_csv() == files["motion.csv"]
    assert w.motion3d_csv() == files["motion3d.csv"]
    assert w.bvh() == files["motion.bvh"]
    assert w.metrics_json() == files["metrics.json"]


def test_arrays_are_the_walks_frames():
    w = fuzzygait.walk(terrain="stairs:0.17:0.28:4", steps=6)
    n = len(w.time)
    assert n > 100
    assert w.angles.shape == (n, 8)
    assert w.points.shape == (n, 2, 6, 2)
    assert w.points3d.shape == (n, 22, 3)
    assert w.contacts.shape == (n, 2) and w.contacts.dtype == np.bool_
    assert np.all(np.diff(w.time) > 0)
    rows = [line.split(",") for line in w.motion_csv().splitlines()[1:]]
    csv = np.array(rows, dtype=float)
    assert np.allclose(w.angles, csv[:, 5:13], atol=5e-5)  # motion.csv keeps 4 decimals of a degree
    assert np.allclose(w.points.reshape(n, 24), csv[:, 13:37], atol=5e-7)
    assert np.array_equal(w.contacts, csv[:, 37:39] != 0)
    names = fuzzygait.point_names_3d()
    assert names[0] == "pelvis" and names[-1] == "R_wrist" and len(names) == 22
    # The 3D pelvis stays between the feet and the body stands on the stairs, not in them.
    assert np.all(np.abs(w.points3d[:, 0, 2]) < 0.05)
    assert w.steps_taken == 6 and w.speed == pytest.approx(w.step_m * w.tempo / 60.0)


@pytest.mark.parametrize(
    "keywords, message",
    [
        (dict(terrain="stairs:0.17"), "expected stairs:RISE:RUN:COUNT"),
        (dict(height=-1.0), "height: expected a positive number"),
        (dict(steps=0), "steps: expected 1 to 100000, got 0"),
        (dict(fps=0.5), "fps: expected 1 to 1000"),
        (dict(speed=1.0, step=0.7, tempo=100.0), "give at most two"),
        (dict(controllers="no_such_set"), "neither a shipped set"),
        (dict(scene="no_such_scene.json"), "no_such_scene.json"),
        (dict(scene="a.json", terrain="slope:5"), "give either terrain or scene, not both"),
    ],
)
def test_bad_arguments_raise_with_the_librarys_message(keywords, message):
    with pytest.raises(fuzzygait.Error, match=message.replace("(", r"\(").replace(")", r"\)")):
        fuzzygait.walk(**keywords)


def test_a_malformed_scene_names_its_file_line_and_column(tmp_path):
    scene = tmp_path / "scene.json"
    scene.write_text('{"segments": [\n  {"type": "slope", "degrees": 75, "length": 2}\n]}')
    with pytest.raises(ValueError) as raised:
        fuzzygait.walk(scene=str(scene))
    assert str(scene) + ":2:" in str(raised.value)
    assert "expected an inclination between -60 and 60 degrees" in str(raised.value)


def test_a_malformed_controller_names_its_file_and_line(tmp_path):
    folder = tmp_path / "set"
    folder.mkdir()
    for f in (SOURCE / "data" / "controllers" / "default").iterdir():
        (folder / f.name).write_text(f.read_text())
    (folder / "knee_lift.fll").write_text("Engine: knee_lift\nInputVariable: alpha\n  range: 0 nope\n")
    with pytest.raises(fuzzygait.Error) as raised:
        fuzzygait.check_controller_set(str(folder))
    assert "knee_lift.fll:3:" in str(raised.value)
    with pytest.raises(fuzzygait.Error):
        fuzzygait.walk(controllers=str(folder))
    fuzzygait.check_controller_set("heavy")


def test_the_example_runs():
    env = dict(os.environ)
    run = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "walk_stairs.py")], env=env,
                         capture_output=True, text=True, check=True)
    assert "frames at 60 fps" in run.stdout


def test_a_crowd_member_walks_bit_for_bit_as_alone_and_the_views_are_the_crowds_memory():
    crowd = fuzzygait.Crowd(5, heights=[1.6, 1.8], speed=1.2)
    assert len(crowd) == 5
    angles, positions, contacts = crowd.angles, crowd.positions, crowd.contacts
    assert angles.shape == (5, 9) and positions.shape == (5, 13, 2) and contacts.shape == (5,)
    for _ in range(40):
        crowd.step_frame()
    alone = fuzzygait.walk(height=1.8, speed=1.2, steps=8)
    # The views taken before stepping show the stepped poses: they are the crowd's arrays, not copies.
    assert np.array_equal(angles[1, 1:], alone.angles[40])
    assert np.array_equal(positions[1, 0], alone.root[40])
    assert contacts[1] == alone.contacts[40][0] * 1 + alone.contacts[40][1] * 2
    assert np.array_equal(angles[3], crowd.angles[3]) and not angles.flags.owndata
    crowd.step_frames(5)
    assert crowd.time == pytest.approx(45 / 60.0)


def test_a_crowd_poses_each_member_in_3d_as_its_walk_alone():
    crowd = fuzzygait.Crowd(4, terrain="stairs:0.16:0.29:5", heights=[1.6, 1.9], body3d=True)
    rotations, roots, points = crowd.rotations3d, crowd.roots3d, crowd.points3d
    assert rotations.shape == (4, 20, 4) and roots.shape == (4, 3) and points.shape == (4, 22, 3)
    assert len(fuzzygait.joint_names_3d()) == 20 and fuzzygait.joint_names_3d()[0] == "Hips"
    for _ in range(50):
        crowd.step_frame()
    alone = fuzzygait.walk(terrain="stairs:0.16:0.29:5", height=1.9, steps=8)
    assert np.array_equal(points[3], alone.points3d[50])  # the views show the stepped frame
    assert np.array_equal(roots[1], points[1, 0])  # the pelvis point is the Hips
    assert np.allclose(np.linalg.norm(rotations, axis=2), 1.0)
    assert np.abs(points[:, 0, 2]).max() > 0.005  # the pelvis sways off the walking line


def test_a_crowd_without_3d_has_no_3d_arrays():
    crowd = fuzzygait.Crowd(2)
    with pytest.raises(fuzzygait.Error, match="body3d=True"):
        crowd.points3d
    with pytest.raises(fuzzygait.Error, match="body3d=True"):
        crowd.rotations3d


def test_a_bad_crowd_is_refused():
    with pytest.raises(fuzzygait.Error, match="count: expected 1 to 1000000"):
        fuzzygait.Crowd(0)
    with pytest.raises(fuzzygait.Error, match="heights: expected at least one"):
        fuzzygait.Crowd(3, heights=[])
    with pytest.raises(fuzzygait.Error, match="body height"):
        fuzzygait.Crowd(3, heights=[9.0])
    with pytest.raises(fuzzygait.Error, match="expected stairs:RISE:RUN:COUNT"):
        fuzzygait.Crowd(3, terrain="stairs:1")
