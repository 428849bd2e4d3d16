"""Per-task tests of `euclid_nb.core.envs`: dims and episode length of all 15 tasks, custom rewards against their formulas
(recomputed from the raw MuJoCo state), determinism, agreement with the stock dm_control tasks, and a clean import."""
import math, os, subprocess, sys

import numpy as np
import pytest
from dm_env import specs

from euclid_nb.core import envs as E
from euclid_nb.testing import REWARD_CHECKS, reward_pairs

EXPECTED = {"walker": (24, 6, 1000, 2), "quadruped": (78, 12, 1000, 4), "jaco": (55, 9, 250, 2),
            "humanoid": (67, 21, 1000, 2)}  # obs dim, action dim, episode frames, default action repeat


# ---- dims, specs and episode length of every task -------------------------------------------------------------

@pytest.mark.parametrize("task", E.TASKS)
def test_dims_and_episode_length(task):
    obs_dim, act_dim, frames, repeat = EXPECTED[E.domain_of(task)]
    env = E.make_env(task, seed=0)
    assert (env.task_name, env.domain, env.action_repeat) == (task, E.domain_of(task), repeat)
    assert (env.episode_frames, env.episode_steps) == (frames, frames // repeat)
    a_spec, o_spec = env.action_spec(), env.observation_spec()
    assert isinstance(a_spec, specs.BoundedArray) and a_spec.shape == (act_dim,) and a_spec.dtype == np.float32
    assert np.all(a_spec.minimum == -1) and np.all(a_spec.maximum == 1)
    assert type(o_spec) is specs.Array and o_spec.shape == (obs_dim,) and o_spec.dtype == np.float32
    rng = np.random.default_rng(0)
    ts, steps, nframes, ret = env.reset(), 0, 0, 0.0
    assert ts.first() and ts.reward == 0.0 and ts.observation.shape == (obs_dim,) and ts.observation.dtype == np.float32
    while not ts.last():
        ts = env.step(rng.uniform(-1, 1, act_dim).astype(np.float32))
        steps += 1; nframes += env.last_step_frames
        assert isinstance(ts.reward, float) and math.isfinite(ts.reward) and ts.discount == 1.0
        assert ts.observation.dtype == np.float32 and ts.observation.shape == (obs_dim,)
        assert ts.reward == env.last_task_reward
        ret += ts.reward
        assert steps <= env.episode_steps
    assert (steps, nframes) == (env.episode_steps, env.episode_frames)
    assert 0.0 <= ret <= env.episode_frames  # every frame's reward is in [0, 1]
    assert np.isclose(env.physics.data.time, E.EPISODE_TIME[env.domain][0])


@pytest.mark.parametrize("repeat", [1, 3, 7])
def test_episode_length_other_repeats(repeat):
    env = E.make_env("walker_walk", action_repeat=repeat)
    ts, steps, frames = env.reset(), 0, 0
    while not ts.last():
        ts = env.step(np.zeros(6)); steps += 1; frames += env.last_step_frames
    assert (steps, frames, env.episode_steps) == (math.ceil(1000 / repeat), 1000, math.ceil(1000 / repeat))


# ---- custom rewards against their formulas ---------------------------------------------------------------------

# the formulas, the kicks and the stepping loop are shared with notebook 01_envs: euclid_nb.testing (08c_testing)

@pytest.mark.parametrize("task", list(REWARD_CHECKS))
def test_custom_reward_formula(task):
    r = reward_pairs(task, 32)
    np.testing.assert_allclose(r[:, 0], r[:, 1], rtol=0, atol=1e-9)
    assert r[:, 0].max() > 0.5 and r[:, 0].min() < 0.4, (r[:, 0].min(), r[:, 0].max())  # not a trivial range

def test_jump_term_is_exercised():
    stand, jump = reward_pairs("quadruped_stand", 32)[:, 0], reward_pairs("quadruped_jump", 32)[:, 0]
    assert np.all(jump <= stand + 1e-12) and np.any(jump < stand - 1e-3) and np.any(np.isclose(jump, stand))


# ---- the custom tasks' models and initial states ---------------------------------------------------------------

@pytest.mark.parametrize("custom,stock", [("walker_flip", "walker_stand"), ("quadruped_stand", "quadruped_walk"),
                                          ("quadruped_jump", "quadruped_walk")])
def test_custom_initial_state_as_stock(custom, stock):
    # same model, same initial-state distribution: the same seed gives the same first observation
    for seed in (0, 1):
        a, b = E.make_env(custom, seed=seed), E.make_env(stock, seed=seed)
        np.testing.assert_array_equal(a.reset().observation, b.reset().observation)
        assert a.physics.model.nq == b.physics.model.nq and a.physics.model.ngeom == b.physics.model.ngeom

def test_quadruped_model_and_drop():
    env = E.make_env("quadruped_stand", seed=2); env.reset()
    p = env.physics
    names = {p.model.id2name(i, "geom") for i in range(p.model.ngeom)}
    assert not {"wall_px", "wall_nx", "wall_py", "wall_ny", "terrain"} & names
    assert "ball" not in {p.model.id2name(i, "body") for i in range(p.model.nbody)}
    assert p.named.model.geom_size["floor"][0] == 10 and p.data.ncon == 0
    q = p.named.data.qpos["root"][3:]
    assert np.isclose(np.linalg.norm(q), 1)
    assert not np.allclose(E.make_env("quadruped_stand", seed=3).reset().observation, env.reset().observation)

@pytest.mark.parametrize("task", E.DOMAINS["jaco"])
def test_jaco_initial_state(task):
    xy = E.JACO_TARGETS[task.removeprefix("jaco_reach_")]
    for seed in (0, 1, 2):
        env = E.make_env(task, seed=seed); o = env.reset().observation
        np.testing.assert_allclose(o[-3:-1], xy, atol=5e-3)  # brick position (settled)
        assert 0 <= o[-1] < 0.03
        tcp = o[30:33]
        assert np.all(tcp >= np.array([-0.1, -0.1, 0.2]) - 1e-3) and np.all(tcp <= np.array([0.1, 0.1, 0.4]) + 1e-3)
        np.testing.assert_allclose(tcp, env.physics.named.data.site_xpos["jaco_arm/jaco_hand/pinchsite"], atol=1e-6)
        rmat = o[33:42].reshape(3, 3)
        assert rmat[2, 2] < -0.99  # pointing down
        assert np.isclose(np.linalg.norm(o[-7:-3]), 1, atol=1e-5)  # brick quaternion


# ---- stock tasks are the dm_control suite's --------------------------------------------------------------------

@pytest.mark.parametrize("task", ["walker_run", "quadruped_walk", "humanoid_stand"])
def test_stock_tasks_match_suite(task):
    from dm_control import suite
    domain, name = task.split("_", 1)
    raw = suite.load(domain, name, task_kwargs={"random": 7})
    env = E.make_env(task, seed=7, action_repeat=1)
    rts, ts = raw.reset(), env.reset()
    flat = lambda o: np.concatenate([np.asarray(v, np.float32).ravel() for v in o.values()])
    np.testing.assert_array_equal(flat(rts.observation), ts.observation)
    lo, hi = raw.action_spec().minimum, raw.action_spec().maximum  # quadruped's ranges are not [-1, 1]
    rng = np.random.default_rng(0)
    for _ in range(20):
        a = rng.uniform(-1, 1, env.action_spec().shape)
        rts, ts = raw.step(lo + (a + 1.0) * 0.5 * (hi - lo)), env.step(a)
        np.testing.assert_array_equal(flat(rts.observation), ts.observation)
        assert rts.reward == ts.reward


# ---- determinism -----------------------------------------------------------------------------------------------

def _episode(task, seed, steps, episodes=2):
    env, rng = E.make_env(task, seed=seed), np.random.default_rng(11)
    obs, rews = [], []
    for _ in range(episodes):
        obs.append(env.reset().observation)
        for _ in range(steps):
            ts = env.step(rng.uniform(-1, 1, env.action_spec().shape)); obs.append(ts.observation); rews.append(ts.reward)
    return np.stack(obs), np.array(rews)

@pytest.mark.parametrize("task", E.TASKS)
def test_determinism(task):
    o1, r1 = _episode(task, 5, 8)
    o2, r2 = _episode(task, 5, 8)
    np.testing.assert_array_equal(o1, o2); np.testing.assert_array_equal(r1, r2)
    o3, _ = _episode(task, 6, 1, episodes=1)
    assert not np.array_equal(o1[0], o3[0])
    assert not np.array_equal(o1[0], o1[9])  # the second episode starts elsewhere


# ---- reward-free, action handling, errors ----------------------------------------------------------------------

@pytest.mark.parametrize("task", ["jaco_reach_bottom_left", "humanoid_run", "walker_flip"])
def test_reward_free(task):
    e1, e2 = E.make_env(task, seed=1), E.make_env(task, seed=1, reward_free=True)
    e1.reset(); e2.reset()
    rng = np.random.default_rng(0)
    for _ in range(10):
        a = rng.uniform(-1, 1, e1.action_spec().shape)
        t1, t2 = e1.step(a), e2.step(a)
        np.testing.assert_array_equal(t1.observation, t2.observation)
        assert t2.reward == 0.0 and e2.last_task_reward == t1.reward == e1.last_task_reward

def test_errors():
    with pytest.raises(ValueError, match="unknown task 'jaco_reach'; valid tasks: " + ", ".join(E.TASKS)):
        E.make_env("jaco_reach")
    for bad in (-1, 1.5, "2", True):
        with pytest.raises(ValueError, match="action_repeat"): E.make_env("walker_walk", action_repeat=bad)
    env = E.make_env("jaco_reach_top_left"); env.reset()
    for bad in (np.zeros(8), np.zeros((9, 1)), np.zeros(10), [0.0] * 8):
        with pytest.raises(ValueError, match=r"shape \(9,\)"): env.step(bad)
    for v in (np.nan, np.inf, -np.inf):
        a = np.zeros(9); a[4] = v
        with pytest.raises(ValueError, match="NaN or inf"): env.step(a)
    assert env.step(np.full(9, 3.0)).mid()  # finite out-of-range actions are clipped

def test_step_before_reset_starts_episode():
    env = E.make_env("walker_stand")
    assert env.step(np.zeros(6)).first()


# ---- import, bench ---------------------------------------------------------------------------------------------

def _import_stderr(extra_env):
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "DISPLAY", "PYOPENGL_PLATFORM")}
    env.update(extra_env)
    code = ("import euclid_nb.core.envs as E, os; e = E.make_env('walker_walk'); e.reset(); e.step([0] * 6); "
            "print(os.environ['MUJOCO_GL'])")
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return r.stdout.strip(), r.stderr

def test_import_without_display_is_quiet():
    gl, err = _import_stderr({})
    assert gl in ("egl", "disable") and "GLFW" not in err and "DISPLAY" not in err, err
    gl, err = _import_stderr({"PYOPENGL_PLATFORM": "osmesa"})  # EGL cannot load: fall back to 'disable'
    assert gl == "disable" and "GLFW" not in err, err
    gl, _ = _import_stderr({"MUJOCO_GL": "disable"})  # the user's choice is kept
    assert gl == "disable"

def test_bench_envs():
    fps = E.bench_envs(frames=300)
    assert set(fps) == set(E.DOMAINS) and all(v > 0 for v in fps.values())


@pytest.mark.parametrize("task", ["walker_stand", "quadruped_jump", "jaco_reach_top_left", "humanoid_walk"])
def test_reseed_replays_an_episode(task):
    "reseed(s) then reset() gives the same initial state and episode as a fresh env with seed s."
    env = E.make_env(task, seed=3)
    env.reset()
    for _ in range(3): env.step(np.zeros(env.action_spec().shape))
    env.reseed(11); a = env.reset().observation
    fresh = E.make_env(task, seed=11).reset().observation
    np.testing.assert_array_equal(a, fresh)
    env.reseed(12); b = env.reset().observation
    assert not np.array_equal(a, b)
