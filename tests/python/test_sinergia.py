"""The sinergia Python module against the bundled scenes (run: PYTHONPATH=build/python pytest tests/python)."""

import os
import pathlib

import numpy as np
import pytest

import sinergia

ROOT = pathlib.Path(__file__).resolve().parents[2]
DUAL = str(ROOT / "scenes" / "dual_arm" / "scene.yaml")
SINGLE = str(ROOT / "scenes" / "single_arm" / "scene.yaml")
URDF = str(ROOT / "scenes" / "robots" / "ur5_hand.urdf")


@pytest.fixture(scope="module")
def dual():
    return sinergia.load_scene(DUAL)


@pytest.fixture(scope="module")
def single():
    return sinergia.load_scene(SINGLE)


def pose_at(x, y, z):
    """A tool pose pointing down (z of the link towards -z of the world) at (x, y, z)."""
    pose = np.eye(4)
    pose[:3, :3] = np.diag([1.0, -1.0, -1.0])
    pose[:3, 3] = [x, y, z]
    return pose


def test_scene_joints_and_configurations(dual, single):
    assert dual.dof == 12 and single.dof == 6
    assert dual.joint_names[0] == "left/shoulder_pan_joint"
    assert dual.joint_names[6] == "right/shoulder_pan_joint"
    assert len(dual.joint_names) == 12
    assert dual.lower.shape == (12,) and np.all(dual.lower < dual.upper)
    assert dual.name == "dual_arm"
    assert list(dual.configurations)[0] == "home"
    for q in dual.configurations.values():
        assert q.dtype == np.float64 and q.shape == (12,)
    assert set(single.configurations) == {"home", "start", "goal"}
    np.testing.assert_allclose(single.configurations["home"], [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0])


def test_bare_urdf_loads():
    scene = sinergia.load_scene(URDF)
    assert scene.dof == 6
    assert "zero" in scene.configurations


def test_named_configurations_are_collision_free(dual, single):
    for scene in (dual, single):
        names = list(scene.configurations)
        batch = scene.in_collision(np.array([scene.configurations[n] for n in names]))
        assert batch.dtype == np.bool_ and batch.shape == (len(names),)
        assert not batch.any(), [n for n, c in zip(names, batch) if c]
        for name in names:
            assert scene.in_collision(scene.configurations[name]) is False
            assert scene.distance(name) > 0.0


def test_hand_inside_the_box_collides(single):
    # the single-arm scene's box stands at (0.55, 0, 0.55), 0.30 m tall: a tcp at its centre is inside it
    solutions, method = single.ik("arm/tcp", pose_at(0.55, 0.0, 0.55), reference="home")
    assert method == "ur5-analytic" and len(solutions) > 0
    for q in solutions:
        np.testing.assert_allclose(single.fk(q, "arm/tcp")[:3, 3], [0.55, 0.0, 0.55], atol=1e-6)
    assert single.in_collision(solutions).all()
    assert single.distance(solutions[0]) == 0.0
    assert any("box" in pair for pair in single.collisions(solutions[0]))


def test_batch_matches_single_checks(single):
    rng = np.random.default_rng(3)
    q = rng.uniform(single.lower, single.upper, size=(200, single.dof))
    batch = single.in_collision(q)
    assert list(batch) == [single.in_collision(row) for row in q]
    assert 0 < batch.sum() < len(q)  # random configurations: some hit the table, some do not


def test_fk_is_a_pose(dual):
    pose = dual.fk("home", "left/tcp")
    assert pose.shape == (4, 4)
    np.testing.assert_allclose(pose[:3, :3].T @ pose[:3, :3], np.eye(3), atol=1e-9)
    np.testing.assert_allclose(pose[3], [0, 0, 0, 1])


def test_plan_joins_start_and_goal_without_collisions(single):
    path, metrics = single.plan("start", "goal", seed=1, time_limit=10.0)
    assert metrics["status"] == "exact" and metrics["solved"]
    assert path.shape[1] == single.dof and len(path) >= 2
    np.testing.assert_allclose(path[0], single.configurations["start"], atol=1e-9)
    np.testing.assert_allclose(path[-1], single.configurations["goal"], atol=1e-9)
    assert not single.in_collision(path).any()
    # the segments between the waypoints at the scene's resolution too
    dense = np.concatenate([np.linspace(a, b, 50) for a, b in zip(path[:-1], path[1:])])
    assert not single.in_collision(dense).any()
    assert metrics["length_rad"] > 0


def test_same_seed_same_path(single):
    a, _ = single.plan(single.configurations["start"], single.configurations["goal"], seed=7)
    b, _ = single.plan("start", "goal", seed=7)
    np.testing.assert_array_equal(a, b)


def test_motion_order_changes_the_checks_not_the_path(dual):
    a, ma = dual.plan("pouring_start", "pouring_goal", seed=3)
    b, mb = dual.plan("pouring_start", "pouring_goal", seed=3, motion_order="in-order")
    np.testing.assert_array_equal(a, b)
    assert ma["motion_order"] == "halving" and mb["motion_order"] == "in-order"
    assert ma["iterations"] == mb["iterations"]
    assert ma["collision_checks"] < mb["collision_checks"]
    with pytest.raises(sinergia.InputError, match="motion_order"):
        dual.plan("home", "assembly_goal", motion_order="sideways")


def test_metric_is_passed_and_a_bad_one_refused(dual):
    a, ma = dual.plan("pouring_start", "pouring_goal", seed=3, params={"range": 0.05})
    b, mb = dual.plan("pouring_start", "pouring_goal", seed=3, metric="ranges", params={"range": 0.05})
    assert ma["metric"] == "radians" and mb["metric"] == "ranges"
    assert mb["solved"]
    assert a.shape != b.shape or not np.array_equal(a, b)
    assert 0.0 <= mb["valid_motions"] <= mb["valid_segments"]
    with pytest.raises(sinergia.InputError, match="metric"):
        dual.plan("home", "assembly_goal", metric="normalized")


def test_plan_in_a_basis(dual):
    rng = np.random.default_rng(1)
    home, goal = dual.configurations["home"], dual.configurations["assembly_goal"]
    # samples around the line home -> goal: B_q holds both ends' projections near them
    t = rng.uniform(0, 1, size=(400, 1))
    samples = home + t * (goal - home) + rng.normal(0, 0.02, size=(400, dual.dof))
    basis = sinergia.synergy_basis(samples, dual.joint_names, name="line")
    path, metrics = dual.plan("home", "assembly_goal", basis=basis, seed=1, time_limit=10.0)
    assert metrics["space"] == "synergy subspace" and metrics["pmds"] == basis.q
    assert metrics["solved"], metrics["message"]
    np.testing.assert_allclose(path[0], home, atol=1e-9)
    np.testing.assert_allclose(path[-1], goal, atol=1e-9)
    assert not dual.in_collision(path).any()


def test_basis_of_random_samples():
    rng = np.random.default_rng(5)
    samples = rng.normal(size=(500, 4)) @ np.diag([3.0, 2.0, 1.0, 0.5])
    basis = sinergia.synergy_basis(samples, ["a", "b", "c", "d"])
    assert basis.joint_names == ["a", "b", "c", "d"]
    np.testing.assert_allclose(basis.vectors.T @ basis.vectors, np.eye(4), atol=1e-9)
    assert np.all(np.diff(basis.sigma) <= 0)
    np.testing.assert_allclose(basis.mean, samples.mean(axis=0))
    assert basis.variance_fraction.sum() == pytest.approx(1.0)
    assert 1 <= basis.q <= 4 and basis.lam > 0 and basis.samples == 500


def test_basis_file_round_trip(tmp_path):
    rng = np.random.default_rng(2)
    basis = sinergia.synergy_basis(rng.normal(size=(50, 3)), name="r")
    file = str(tmp_path / "basis.json")
    basis.save(file)
    again = sinergia.load_basis(file)
    np.testing.assert_allclose(again.vectors, basis.vectors)
    np.testing.assert_allclose(again.sigma, basis.sigma)
    assert again.q == basis.q


def test_likeness_and_task_map():
    rng = np.random.default_rng(4)
    a = sinergia.synergy_basis(rng.normal(size=(300, 3)), name="a")
    b = sinergia.synergy_basis(rng.normal(size=(300, 3)) * [1, 2, 3] + 0.5, name="b")
    c = sinergia.synergy_basis(rng.normal(size=(300, 3)) * [3, 1, 1], name="c")
    assert sinergia.likeness(a, a) == 1.0
    matrix = sinergia.likeness([a, b, c])
    assert matrix.shape == (3, 3)
    np.testing.assert_array_equal(np.diag(matrix), 1.0)
    np.testing.assert_allclose(matrix, matrix.T)
    assert np.all((matrix > 0) & (matrix <= 1))
    tmap = sinergia.task_map([a, b, c], dims=2, origin="a")
    assert tmap["tasks"] == ["a", "b", "c"] and tmap["points"].shape == (3, 2)


def test_human_likeness_of_a_plan(dual):
    path, metrics = dual.plan("home", "assembly_goal", seed=1)
    assert metrics["solved"]
    q = dual.human_likeness(path)
    assert 0.0 <= q["index"] <= 1.0
    assert metrics["human_likeness"] == pytest.approx(q["index"])


def test_bad_path_raises_input_error_naming_the_file(tmp_path):
    missing = str(tmp_path / "no_such_scene.yaml")
    with pytest.raises(sinergia.InputError, match="no_such_scene.yaml") as error:
        sinergia.load_scene(missing)
    assert isinstance(error.value, ValueError)
    assert error.value.file.endswith("no_such_scene.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("scene: x\nrobots: 3\n")
    with pytest.raises(sinergia.InputError, match="bad.yaml"):
        sinergia.load_scene(str(bad))
    with pytest.raises(sinergia.InputError, match="basis.json"):
        sinergia.load_basis(str(tmp_path / "basis.json"))


def test_bad_arguments_raise_input_error(single):
    with pytest.raises(sinergia.InputError, match="nowhere"):
        single.plan("nowhere", "goal")
    with pytest.raises(sinergia.InputError, match="planner"):
        single.plan("start", "goal", planner="NoSuchPlanner")
    with pytest.raises(sinergia.InputError):
        single.in_collision(np.zeros((3, 5)))
    with pytest.raises(sinergia.InputError, match="link"):
        single.fk("home", "arm/no_link")


def test_arguments_are_checked_as_the_cli_checks_its_options(single, dual):
    """Every argument is bounded and typed as the CLI's option is: an error naming it, never a crash or a hang."""
    a = np.array([-2.207, 2.97, 2.45, 2.026, -0.126, -1.682])
    for kwargs, name in [({"time_limit": float("inf")}, "time_limit"), ({"time_limit": 0.0}, "time_limit"),
                         ({"resolution": float("inf")}, "resolution"), ({"resolution": float("nan")}, "resolution"),
                         ({"resolution": 1e-12}, "resolution"), ({"seed": -1}, "seed"), ({"seed": 2**32}, "seed"),
                         ({"seed": 1.5}, "seed")]:
        with pytest.raises(sinergia.InputError, match=f"'{name}'"):
            single.plan(a, "goal", **kwargs)
    _, basis = dual.demonstrate("assembly", operators=1, executions=2, seed=1)
    for kwargs, name in [({"pmds": -3}, "pmds"), ({"pmds": basis.dimension + 1}, "pmds"), ({"threads": -4}, "threads"),
                         ({"queries": 2**31 - 1}, "queries"), ({"select": 0}, "select"), ({"queries": 0}, "queries")]:
        with pytest.raises(sinergia.InputError, match=f"'{name}'"):
            dual.plan_task("assembly", basis=basis, **kwargs)
    with pytest.raises(TypeError, match="'basis': expected a sinergia.Basis, got str"):
        single.plan("start", "goal", basis="basis.json")
    with pytest.raises(TypeError, match="'sectors'"):
        single.plan("start", "goal", sectors=5)
    for kwargs, name in [({"operators": 2**31 - 1}, "operators"), ({"executions": 0}, "executions"),
                         ({"operators": 100, "executions": 100}, "executions")]:
        with pytest.raises(sinergia.InputError, match=f"'{name}'"):
            dual.demonstrate("assembly", **kwargs)
    with pytest.raises(sinergia.InputError, match="'runs'"):
        sinergia.run_benchmark(str(ROOT / "scenes" / "dual_arm" / "experiments" / "smoke.yaml"), runs=2**31 - 1)

    # one configuration is one (dof,) vector
    with pytest.raises(sinergia.InputError, match=r"expected shape \(6,\), got \(1, 6\)"):
        single.configuration(np.zeros((1, 6)))
    # a pose's last row is [0, 0, 0, 1]: a transposed one is refused, not solved as another pose
    pose = single.fk("home", "arm/tcp")
    assert len(single.ik("arm/tcp", pose)[0]) > 0
    with pytest.raises(sinergia.InputError, match="last row"):
        single.ik("arm/tcp", pose.T)


def test_synergy_arguments_are_checked(dual):
    rng = np.random.default_rng(0)
    with pytest.raises(sinergia.InputError, match="at least 1 joint|columns"):
        sinergia.synergy_basis(np.zeros((5, 0)))
    with pytest.raises(sinergia.InputError, match="within"):
        sinergia.synergy_basis(np.array([[1e170, 0.0], [-1e170, 1.0], [0.0, 2.0]]))
    with pytest.raises(TypeError, match="'joint_names'"):
        sinergia.synergy_basis(rng.normal(size=(10, 2)), joint_names="ab")
    a = sinergia.synergy_basis(rng.normal(size=(100, 4)))
    c = sinergia.synergy_basis(rng.normal(size=(100, 4)) * [1, 2, 3, 4])
    for floor in (-1.0, float("nan"), float("inf")):
        with pytest.raises(sinergia.InputError, match="'variance_floor'"):
            sinergia.likeness(a, c, variance_floor=floor)
    # two bases of joints that never moved, at different means: no likeness without a floor (was L = 1)
    x, y = sinergia.synergy_basis(np.ones((5, 3))), sinergia.synergy_basis(2 * np.ones((5, 3)))
    assert sinergia.likeness(x, y) < 1e-6
    with pytest.raises(sinergia.InputError, match="singular"):
        sinergia.likeness(x, y, variance_floor=0.0)
    # a basis's arrays are what its PCA gave: read-only; q and lam are set with checks
    with pytest.raises(AttributeError):
        a.mean = a.mean[:2].copy()
    with pytest.raises(sinergia.InputError, match="'q'"):
        a.q = 5
    with pytest.raises(sinergia.InputError, match="'lam'"):
        a.lam = float("nan")
    a.q, a.lam = 2, 2.0
    assert (a.q, a.lam) == (2, 2.0)
    # a likeness matrix as the taskmap command reads it
    for matrix in ([[1, np.nan], [np.nan, 1]], [[1, 5.0], [-5.0, 1]], [[1, 0.2], [0.3, 1]], [[0.5, 0.2], [0.2, 1]]):
        with pytest.raises(sinergia.InputError, match="likeness"):
            sinergia.task_map(np.array(matrix), ["a", "b"], dims=2)
    with pytest.raises(sinergia.InputError, match="'family_threshold'"):
        sinergia.task_map([a, c], family_threshold=float("nan"))
    # a velocity partition locates configurations of its own joints
    partition = sinergia.load_partition(str(ROOT / "scenes" / "dual_arm" / "free.partition.json"))
    for q in (np.zeros(0), np.zeros(2), np.full(12, np.nan)):
        with pytest.raises(sinergia.InputError, match="'q'"):
            partition.locate(q)
    assert partition.locate(dual.configurations["home"]) >= 0


def _interrupted_after(seconds, call):
    """Runs call() with SIGINT sent after `seconds`; the seconds it took to raise KeyboardInterrupt."""
    import _thread
    import signal
    import threading
    import time

    # Python handles SIGINT only where it was not ignored at its start (a background job's is):
    # handle it here as an interactive session does
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(seconds, _thread.interrupt_main)
        begin = time.monotonic()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            call()
        timer.cancel()
        return time.monotonic() - begin
    finally:
        signal.signal(signal.SIGINT, previous)


def test_ctrl_c_stops_a_plan(single):
    """SIGINT during a plan raises KeyboardInterrupt soon after, not at the end of the time limit."""
    assert _interrupted_after(0.5, lambda: single.plan("start", "goal", planner="RRTstar", time_limit=120)) < 60


def test_ctrl_c_stops_the_sampling_of_task_queries(dual):
    """100000 task queries take half a minute to sample: Ctrl-C stops them, not only the planners."""
    assert _interrupted_after(0.5, lambda: dual.plan_task("assembly", queries=100000, threads=1)) < 10


def test_demonstration_basis_plans_a_task(dual):
    samples, basis = dual.demonstrate("assembly", operators=1, executions=3, seed=1)
    assert samples.shape[1] == dual.dof and basis.samples == len(samples)
    again = sinergia.synergy_basis(samples, dual.joint_names)
    np.testing.assert_allclose(again.sigma, basis.sigma)
    assert basis.data_hash == again.data_hash
    path, metrics = dual.plan_task("assembly", basis=basis, queries=20, select=3, seed=1, time_limit=5)
    assert metrics["status"] == "exact", metrics["message"]
    assert not dual.in_collision(path).any()


def test_benchmark_runs():
    records = sinergia.run_benchmark(str(ROOT / "scenes" / "dual_arm" / "experiments" / "smoke.yaml"), runs=1, time_limit=2)
    assert {r["task"] for r in records} == {"pouring", "box"}
    assert all(r["status"] == "exact" for r in records)


def test_scene_shared_by_threads(single):
    from concurrent.futures import ThreadPoolExecutor

    q = np.random.default_rng(8).uniform(single.lower, single.upper, size=(2000, single.dof))
    expected = single.in_collision(q)
    with ThreadPoolExecutor(max_workers=3) as pool:
        results = list(pool.map(single.in_collision, [q] * 6))
    for r in results:
        np.testing.assert_array_equal(r, expected)


def cli_path():
    """The sinergia-cli binary, or skip (fail under CI) when it is not built."""
    cli = os.environ.get("SINERGIA_CLI", str(ROOT / "build" / "app" / "sinergia-cli"))
    if not os.path.isfile(cli):
        if os.environ.get("CI"):
            pytest.fail("CI builds sinergia-cli, but SINERGIA_CLI does not name it")
        pytest.skip("sinergia-cli is not built")
    return cli


def cli_check(scene_path, q):
    """`sinergia-cli check` of q (its JSON); skips (fails under CI) when the CLI is not built."""
    import json
    import subprocess

    cli = cli_path()
    text = ",".join(repr(float(v)) for v in q)
    out = subprocess.run([cli, "check", scene_path, "--config", text], capture_output=True, text=True, check=False)
    return json.loads(out.stdout)


def test_collisions_agree_with_the_cli(single):
    solutions, _ = single.ik("arm/tcp", pose_at(0.55, 0.0, 0.55), reference="home")
    rng = np.random.default_rng(11)
    qs = list(single.configurations.values()) + [solutions[0]] + list(rng.uniform(single.lower, single.upper, size=(6, single.dof)))
    for q in qs:
        report = cli_check(SINGLE, q)
        assert (len(report["collisions"]) > 0) == single.in_collision(q)
        assert sorted(map(sorted, report["collisions"])) == sorted(map(sorted, single.collisions(q)))


KAUTHAM_UR5 = ROOT.parent / "shared" / "data" / "kautham" / "demos" / "OMPL_geo_demos" / "UR5" / "ur5_table.xml"


def test_kautham_problem_is_a_scene():
    """A Kautham problem loads as it is: its queries are named configurations; plan one."""
    if not KAUTHAM_UR5.exists():
        if os.environ.get("CI"):
            pytest.fail(f"CI has ../shared/data, but {KAUTHAM_UR5} is missing")
        pytest.skip("shared data not found")
    scene = sinergia.load_scene(str(KAUTHAM_UR5))
    assert scene.dof == 6
    start, goal = scene.configurations["query1_init"], scene.configurations["query1_goal"]
    assert np.isclose(start[0], -6.2831853 + 0.438 * 2 * 6.2831853)
    assert not scene.in_collision(np.array([start, goal])).any()
    path, metrics = scene.plan("query1_init", "query1_goal", planner="RRTConnect", seed=1, time_limit=5)
    assert metrics["status"] == "exact"
    assert np.allclose(path[0], start) and np.allclose(path[-1], goal)


MOBILE = str(ROOT / "scenes" / "mobile_base" / "scene.yaml")


def test_mobile_base_plans_in_its_annular_sectors(tmp_path):
    """Seed 000's mobile base: a partition of 24 walks (base walk, map, partition), read and planned in."""
    import subprocess

    cli = cli_path()
    markers, joints, sectors_file = tmp_path / "m.csv", tmp_path / "j.csv", tmp_path / "s.json"
    for args in (["base", "walk", "--out", str(markers), "--count", "24"], ["base", "map", str(markers), "--out", str(joints)],
                 ["base", "partition", str(joints), "--out", str(sectors_file), "--min-samples", "150"]):
        subprocess.run([cli] + args, capture_output=True, check=True)
    sectors = sinergia.load_sectors(str(sectors_file))
    assert len(sectors.leaves) >= 2 and sectors.pca == "base+arms" and sectors.has_points
    assert sectors.base_joints == ["mobile/base_x", "mobile/base_y", "mobile/base_yaw"] and len(sectors.joint_names) == 12
    # every leaf holds its own middle; its basis is the arms' B_p, its points are in its base-and-arms box
    for leaf in sectors.leaves:
        s = sectors.sector(leaf)
        assert s["leaf"] and s["p"] == s["basis"].q and s["samples"] >= 150
        assert sectors.locate(sum(s["rho"]) / 2, sum(s["phi"]) / 2) == leaf
        assert s["points"].shape == (min(s["samples"], 500), s["coupled_basis"].q)
    assert all(0.0 <= likeness <= 1.0 for _, _, likeness in sectors.neighbours())
    with pytest.raises(sinergia.InputError, match="no node"):
        sectors.sector(10000)

    # demonstration 1 walking in: from its first sample to one two thirds of the way
    scene = sinergia.load_scene(MOBILE)
    names = open(joints).readline().strip().split(",")
    table = np.loadtxt(joints, delimiter=",", skiprows=1)
    walk = table[table[:, names.index("execution")] == 1][:, names.index(scene.joint_names[0]):]
    start, goal = walk[0], walk[2 * len(walk) // 3]
    assert not scene.in_collision(np.array([start, goal])).any()
    rho, phi = sectors.polar(start[0], start[1])
    assert 2.0 < rho < 3.4
    path, metrics = scene.plan(start, goal, sectors=sectors, seed=1)
    assert metrics["status"] == "exact" and "start_sector" in metrics
    assert np.allclose(path[0], start) and np.allclose(path[-1], goal)
    again, _ = scene.plan(start, goal, sectors=sectors, seed=1)
    np.testing.assert_array_equal(path, again)  # same seed, same path
    gaussian, metrics = scene.plan(start, goal, sectors=sectors, sector_draw="gaussian", seed=1)
    assert metrics["status"] == "exact"
    wide, metrics = scene.plan(start, goal, sectors=sectors, kernel_width=3.0, seed=1)
    assert metrics["status"] == "exact"
    with pytest.raises(sinergia.InputError, match="kernel_width"):
        scene.plan(start, goal, sectors=sectors, sector_draw="gaussian", kernel_width=2.0)
    with pytest.raises(sinergia.InputError, match="kernel_width"):
        scene.plan(start, goal, sectors=sectors, kernel_width=0.0)
    with pytest.raises(sinergia.InputError, match="sector_draw"):
        scene.plan(start, goal, sector_draw="gaussian")
    with pytest.raises(sinergia.InputError, match="sector_draw"):
        scene.plan(start, goal, sectors=sectors, sector_draw="sideways")
    with pytest.raises(sinergia.InputError):  # the partition's joints are not the dual-arm scene's
        sinergia.load_scene(DUAL).plan("home", "home", sectors=sectors)


def test_bad_arguments_are_typed_errors_not_crashes(single, tmp_path):
    """Found by an audit of the module: each was a segfault, a silently wrong result or an untyped error."""
    # no rows, or names the basis file's reader refuses
    with pytest.raises(sinergia.InputError, match="at least 2 samples"):
        sinergia.synergy_basis(np.zeros((0, 3)))
    for names, why in ((["a", "a", "b"], "given twice"), (["", "b", "c"], "is empty")):
        with pytest.raises(sinergia.InputError, match=why):
            sinergia.synergy_basis(np.random.default_rng(1).normal(size=(10, 3)), names)
    # complex, boolean and text arrays are not taken for numbers
    for bad in (np.ones((10, 3)) * 1j, np.ones((10, 3), dtype=bool), [["1", "2", "3"]] * 10):
        with pytest.raises(sinergia.InputError, match="'samples'"):
            sinergia.synergy_basis(bad)
    with pytest.raises(sinergia.InputError, match="'q'"):
        single.fk(np.zeros(6, dtype=complex), "arm/tcp")
    # the root link: no joint moves it, so an unreachable pose has no solution
    solutions, _ = single.ik("arm/base_link", single.fk("home", "arm/tcp"))
    assert len(solutions) == 0
    # a NUL in a file name would read another file
    with pytest.raises(sinergia.InputError, match="NUL"):
        sinergia.load_scene(SINGLE + "\0/../nothing.yaml")
    # a file whose bytes are not UTF-8 still gives the error, with its file
    bad = tmp_path / "latin.json"
    bad.write_bytes(b"\xff")
    with pytest.raises(sinergia.InputError) as error:
        sinergia.load_basis(str(bad))
    assert error.value.file == str(bad)
    # an empty numpy array is an empty likeness matrix, not an empty list of bases
    with pytest.raises(sinergia.InputError, match="'likeness'|'tasks'"):
        sinergia.task_map(np.zeros((0, 0)), [])


def test_file_names_may_be_paths(tmp_path):
    """pathlib.Path (any os.PathLike) wherever a file name is read or written."""
    scene = sinergia.load_scene(pathlib.Path(SINGLE))
    basis = sinergia.synergy_basis(np.random.default_rng(2).normal(size=(20, 6)), scene.joint_names)
    basis.save(tmp_path / "b.json")
    assert sinergia.load_basis(tmp_path / "b.json").joint_names == scene.joint_names
    with pytest.raises(TypeError, match="'path'"):
        sinergia.load_scene(3)


def test_numbers_and_flags_are_not_each_other(single):
    """time_limit=True ran a 1 s plan and simplify=None was taken as False; each is now a TypeError naming it."""
    for kwargs, name in (({"time_limit": True}, "time_limit"), ({"simplify": None}, "simplify"),
                         ({"resolution": "0.01"}, "resolution"), ({"human_likeness": 1}, "human_likeness")):
        with pytest.raises(TypeError, match=f"'{name}'"):
            single.plan("start", "goal", **kwargs)
    path, metrics = single.plan("start", "goal", time_limit=np.float32(5), simplify=np.bool_(True))
    assert metrics["status"] == "exact"


def test_the_other_numbers_are_typed_too(dual):
    """synergy_basis, likeness, task_map, Basis.lam: a bool or text is not a number, named."""
    samples = np.random.default_rng(3).normal(size=(30, 3))
    basis = sinergia.synergy_basis(samples, alpha=np.float64(0.05))
    for call, name in ((lambda: sinergia.synergy_basis(samples, alpha=True), "alpha"),
                       (lambda: sinergia.likeness(basis, basis, variance_floor="0"), "variance_floor"),
                       (lambda: sinergia.task_map(np.eye(3), ["a", "b", "c"], family_threshold=False), "family_threshold"),
                       (lambda: setattr(basis, "lam", "2"), "lam")):
        with pytest.raises(TypeError, match=f"'{name}'"):
            call()
