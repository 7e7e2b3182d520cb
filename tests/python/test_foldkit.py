# The Python module foldkit (docs/python.md), run by ctest (tests/python/CMakeLists.txt) with the
# built module on PYTHONPATH and Debian's /usr/bin/python3.
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

import foldkit

SOURCE = Path(os.environ.get("FOLDKIT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
MODELS = SOURCE.parent / "shared" / "models"
BUNNY = MODELS / "paper" / "bunny-128.off"
BIG_BUNNY = MODELS / "classic" / "bunny-3674.obj"


@pytest.fixture(scope="module")
def bunny():
    return foldkit.load(str(BUNNY))


@pytest.fixture(scope="module")
def small_bunny(bunny):
    return bunny.simplify(60)


@pytest.fixture(scope="module")
def small_net(small_bunny):
    return foldkit.unfold(small_bunny, seed=1, time_limit=30, jobs=2)


def cube_arrays(size=20.0):
    v = np.array([[x, y, z] for x in (0, size) for y in (0, size) for z in (0, size)], dtype=float)
    # vertex index = 4x + 2y + z (x, y, z in {0, 1}); two triangles per side, outward
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    f = []
    for a, b, c, d in quads:
        f += [(a, b, c), (a, c, d)]
    return v, np.array(f, dtype=np.int32)


def test_load_gives_numpy_arrays_and_info(bunny):
    assert bunny.vertices.shape == (bunny.info()["vertices"], 3)
    assert bunny.vertices.dtype == np.float64
    assert bunny.faces.shape == (128, 3)
    assert bunny.faces.min() >= 0 and bunny.faces.max() < len(bunny.vertices)
    info = bunny.info()
    assert info["closed_manifold"] and info["genus"] == 0 and info["components"] == 1
    assert info["source"] == str(BUNNY)
    assert all(s > 0 for s in info["size_mm"])


def test_load_unit_scales_to_mm(bunny):
    in_cm = foldkit.load(str(BUNNY), unit="cm")
    assert np.allclose(in_cm.vertices, bunny.vertices * 10)


def test_load_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(foldkit.InputError, match="nothing.off"):
        foldkit.load(str(tmp_path / "nothing.off"))
    assert issubclass(foldkit.InputError, ValueError)


def test_bad_options_are_usage_errors(bunny):
    with pytest.raises(foldkit.UsageError):
        foldkit.load(str(BUNNY), unit="furlong")
    with pytest.raises(foldkit.UsageError):
        foldkit.unfold(bunny, path="sideways")


def test_simplify_keeps_a_closed_mesh(bunny, small_bunny):
    assert 50 <= small_bunny.num_faces <= 60
    assert small_bunny.info()["closed_manifold"]
    assert bunny.num_faces == 128  # simplify returns a copy


def test_mesh_from_numpy_arrays_unfolds():
    v, f = cube_arrays()
    cube = foldkit.Mesh(v, f, name="cube")
    assert cube.num_faces == 12 and cube.info()["volume_mm3"] == pytest.approx(8000)
    net = foldkit.unfold(cube, time_limit=10)
    assert net.status == "found" and net.verdict.free


def test_mesh_from_numpy_rejects_bad_indices():
    v, f = cube_arrays()
    f[3, 1] = 99
    with pytest.raises(foldkit.UsageError, match="vertex 99"):
        foldkit.Mesh(v, f)


def test_unfold_gives_a_certified_net(small_bunny, small_net):
    net = small_net
    m = small_bunny.num_faces
    assert net.status == "found"
    assert net.verdict.free and net.verdict.status == "free" and net.verdict.collision is None
    assert net.faces.shape == (m, 3) and net.parent.shape == (m,) and net.fold_angles.shape == (m,)
    assert net.flat.shape == (m, 3, 2)
    assert (net.parent == -1).sum() == net.pieces == 1
    # a tree: every face but the root has a parent face
    assert set(net.parent[net.parent >= 0]) <= set(range(m))
    assert net.fold_angles[net.parent == -1].tolist() == [0.0]


def test_check_both_paths(small_net):
    verdict = small_net.check(path="both")
    assert isinstance(verdict.free, bool)
    assert verdict.path == "both" and set(verdict.paths) == {"linear", "uniform"}
    assert verdict.paths["linear"].free  # the search certified the linear path
    assert verdict.free == all(v.free for v in verdict.paths.values())
    assert verdict.intervals > 0


def test_check_reports_the_first_collision(bunny):
    # A breadth-first net of the bunny overlaps itself flat (`foldkit net --tree bfs`).
    net = foldkit.simple_net(bunny, tree="bfs")
    verdict = net.check("linear")
    assert not verdict.free and not verdict
    assert verdict.status == "collides"
    c = verdict.collision
    assert c.path == "linear" and 0 <= c.face_a < 128 and 0 <= c.face_b < 128 and c.face_a != c.face_b
    assert c.t == pytest.approx(0)  # the flat layout overlaps
    assert "collide" in repr(verdict)


def test_net_file_round_trip(small_net, tmp_path):
    path = tmp_path / "bunny.net.json"
    small_net.check("both")
    small_net.save(str(path))
    again = foldkit.read_net(str(path))
    assert np.array_equal(again.parent, small_net.parent)
    assert np.array_equal(again.faces, small_net.faces)
    assert np.allclose(again.flat, small_net.flat)
    assert again.verdicts["linear"].free and again.verdicts["uniform"].status == small_net.verdicts["uniform"].status
    with pytest.raises(foldkit.InputError):
        path.write_text("{}")
        foldkit.read_net(str(path))


def test_layout_writes_a_pdf(small_net, tmp_path):
    layout = foldkit.layout(small_net, paper="a4", height_mm=100)
    assert layout.pages >= 1 and layout.paper[0] == "A4"
    files = layout.save(str(tmp_path / "bunny.pdf"))
    assert files == [str(tmp_path / "bunny.pdf")]
    assert (tmp_path / "bunny.pdf").read_bytes()[:4] == b"%PDF"
    layout.save(str(tmp_path / "bunny.layout.json"))
    assert '"pages"' in (tmp_path / "bunny.layout.json").read_text()
    with pytest.raises(foldkit.UsageError, match="paper"):
        foldkit.layout(small_net, paper="napkin")


def test_progress_reaches_the_callable(bunny):
    events = []
    foldkit.unfold(bunny, time_limit=30, progress=events.append)
    assert events and all(isinstance(e, foldkit.Progress) for e in events)
    assert any(e.stage == "unfold" for e in events)


def test_an_exception_in_the_progress_callable_stops_the_call():
    big = foldkit.load(str(BIG_BUNNY), faces=600)
    calls = []

    def fail(event):
        calls.append(event)
        raise RuntimeError("stop here")

    start = time.monotonic()
    with pytest.raises(RuntimeError, match="stop here"):
        foldkit.unfold(big, time_limit=60, progress=fail)
    assert time.monotonic() - start < 20  # not the 60 s the search would take
    assert len(calls) == 1  # no events after the failure


def test_ctrl_c_raises_keyboard_interrupt():
    # In a child process, so that the SIGINT reaches a main thread that is inside foldkit.unfold.
    script = textwrap.dedent(f"""
        import os, signal, sys, time
        import foldkit
        big = foldkit.load({str(BIG_BUNNY)!r}, faces=600)
        sent = []
        def interrupt(event):
            if not sent:
                sent.append(time.monotonic())
                os.kill(os.getpid(), signal.SIGINT)
        try:
            foldkit.unfold(big, time_limit=60, progress=interrupt)
        except KeyboardInterrupt:
            print("interrupted after %.1f s" % (time.monotonic() - sent[0]))
            sys.exit(0)
        print("not interrupted")
        sys.exit(1)
    """)
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    seconds = float(run.stdout.split()[2])
    assert seconds < 10  # the search stopped, instead of running to its 60 s limit


def test_kit(tmp_path):
    kit = tmp_path / "bunny-kit.toml"
    kit.write_text(textwrap.dedent(f"""
        format = "foldkit-kit"
        version = 1
        title = "Bunny"
        paper = "A4"
        material = "card-160gsm"

        [[models]]
        name = "bunny"
        mesh = {str(BUNNY)!r}
        unit = "mm"
        faces = 60
        height_mm = 80
    """))
    out = tmp_path / "kit"
    result = foldkit.kit(str(kit), str(out))
    assert result["all_made"], result
    assert [m["name"] for m in result["models"]] == ["bunny"]
    assert result["models"][0]["linear"] == "free"
    assert Path(result["pdf"]).read_bytes()[:4] == b"%PDF"
    assert (out / "report.json").exists() and (out / "bunny.net.json").exists()


def test_long_calls_release_the_gil():
    import threading

    big = foldkit.load(str(BIG_BUNNY), faces=600)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.01)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        net = foldkit.unfold(big, time_limit=1.5, jobs=1)  # at most 1.5 s (the search may now finish first)
    finally:
        done.set()
        counter.join()
    assert net.status in ("found", "out_of_budget")  # the shared Outcome words (foldkit/stop.hpp)
    assert len(ticks) > 50  # the other thread ran while unfold did (~150 ticks in 1.5 s)
