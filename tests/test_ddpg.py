"""Tests of `euclid_nb.agents.ddpg` that need real environments, files or a GPU, or loop over many cases:
every exploration method x reward-labelling choice, a pre-train -> snapshot -> fine-tune round on walker with the
same calls the training loop makes, and the same on CUDA when a GPU is present."""
import numpy as np
import pytest
import torch

from euclid_nb.core.buffer import ReplayBuffer
from euclid_nb.core.config import make_config
from euclid_nb.agents.ddpg import DDPGAgent, finetune_ddpg_agent
from euclid_nb.agents.snapshot import read_snapshot, save_snapshot, validate_snapshot
from euclid_nb.core.envs import make_env, PRETRAIN_TASKS

torch.set_num_threads(1)
METHODS = ("disagreement", "apt", "diayn", "cic", "random")


def smoke_cfg(*over):
    return make_config("smoke", "ddpg.hidden_dim=32", "ddpg.batch_size=16", "env.action_repeat=1", *over)


def collect(agent, env, buffer, steps, cfg, mode, seed_steps, device="cpu"):
    "What `euclid_nb.run.train.run` does per agent step for a DDPG agent (random seed steps, the skill hooks, updates)."
    ts = env.reset(); buffer.start_episode(ts.observation); agent.begin_episode()
    metrics = []
    for step in range(steps):
        if mode == "pretrain": agent.on_step(step)  # the loop's hook: a new skill every explore.skill_every_steps
        a = agent.act(ts.observation, random=step < seed_steps)
        assert a.shape == env.action_spec().shape and np.abs(a).max() <= 1
        ts = env.step(a)
        buffer.add(a, float(ts.reward or 0.0), ts.observation, tag=0, **agent.transition_extras())
        if step >= seed_steps and buffer.can_sample(cfg.ddpg.nstep): metrics.append(agent.update(buffer))
        if ts.last(): ts = env.reset(); buffer.start_episode(ts.observation)
    return [m for m in metrics if m]


@pytest.mark.parametrize("transition", ["nstep", "step"])
@pytest.mark.parametrize("method", METHODS)
def test_pretrain_every_method(method, transition):
    cfg = smoke_cfg(f"explore.method={method}", f"ddpg.intrinsic_transition={transition}")
    torch.manual_seed(0)
    env = make_env("walker_stand", seed=0, action_repeat=1, reward_free=True)
    obs_dim, act_dim = env.observation_spec().shape[0], env.action_spec().shape[0]
    agent = DDPGAgent(obs_dim, act_dim, cfg, mode="pretrain", domain="walker")
    buf = ReplayBuffer(obs_dim, act_dim, 2000, extras={"skill": agent.skill_dim} if agent.skill_dim else None)
    ms = collect(agent, env, buf, 80, cfg, "pretrain", seed_steps=20)
    assert len(ms) == 30 and agent.updates == 30  # 60 update calls, every second one updates
    assert all(np.isfinite(list(m.values())).all() for m in ms)
    assert all(m["batch_reward"] == m["intrinsic_reward"] for m in ms)
    if method == "random": assert agent.acts_randomly and all(m["intrinsic_reward"] == 0 for m in ms)
    assert validate_snapshot(agent.snapshot(frames=80))["kind"] == "ddpg"


def test_pretrain_snapshot_finetune_walker(tmp_path):
    "DIAYN pre-training on walker (reward-free), snapshot file, fine-tuning on walker_stand with the fixed skill."
    cfg = smoke_cfg("explore.method=diayn")
    torch.manual_seed(0)
    env = make_env(PRETRAIN_TASKS["walker"], seed=0, action_repeat=1, reward_free=True)
    obs_dim, act_dim = env.observation_spec().shape[0], env.action_spec().shape[0]
    pre = DDPGAgent(obs_dim, act_dim, cfg, mode="pretrain", domain="walker")
    buf = ReplayBuffer(obs_dim, act_dim, 2000, extras={"skill": pre.skill_dim})
    collect(pre, env, buf, 60, cfg, "pretrain", seed_steps=10)
    skills = buf.sample(200, 1).extras["skill"][0]
    assert len({tuple(s.tolist()) for s in skills}) > 1  # skills were resampled
    save_snapshot(pre, tmp_path / "snapshot_60.pt", frames=60)
    snap = read_snapshot(tmp_path / "snapshot_60.pt")
    ft = finetune_ddpg_agent(snap, cfg)
    assert torch.equal(ft.skill, torch.eye(pre.skill_dim)[0])
    task_env = make_env("walker_stand", seed=1, action_repeat=1)
    buf2 = ReplayBuffer(obs_dim, act_dim, 2000, extras={"skill": ft.skill_dim})
    ms = collect(ft, task_env, buf2, 60, cfg, "finetune", seed_steps=10)
    assert ms and all(m["batch_reward"] > 0 for m in ms)  # walker_stand rewards are positive: the task reward is used
    assert (buf2.sample(100, 3).extras["skill"] == ft.skill).all()
    # batched evaluation (one env per episode, as `euclid_nb.run.train.evaluate`)
    envs = [make_env("walker_stand", seed=10 + i, action_repeat=1) for i in range(3)]
    obs = np.stack([e.reset().observation for e in envs])
    acts = ft.act(obs, eval_mode=True)
    assert acts.shape == (3, act_dim) and np.allclose(acts[0], ft.act(obs[0], eval_mode=True), atol=1e-5)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a GPU")
@pytest.mark.parametrize("method", ["apt", "cic"])
def test_cuda(method, tmp_path):
    cfg = smoke_cfg(f"explore.method={method}")
    dev = "cuda"
    pre = DDPGAgent(6, 2, cfg, mode="pretrain", device=dev)
    buf = ReplayBuffer(6, 2, 500, device=dev, extras={"skill": pre.skill_dim} if pre.skill_dim else None)
    rng = np.random.default_rng(0)
    buf.start_episode(rng.normal(size=6))
    for t in range(60):
        if pre.skill_dim and t % 10 == 0: pre.skill = pre.explore.sample_skill(1)[0].to(dev)
        kw = {"skill": pre.skill.cpu().numpy()} if pre.skill_dim else {}
        buf.add(pre.act(rng.normal(size=6)), 0.0, rng.normal(size=6), **kw)
    ms = [pre.update(buf) for _ in range(10)]
    assert all(np.isfinite(list(m.values())).all() for m in ms if m)
    assert pre.act(np.zeros((4, 6)), eval_mode=True).shape == (4, 2)
    sd = pre.state_dict()
    pre2 = DDPGAgent(6, 2, cfg, mode="pretrain", device=dev); pre2.load_state_dict(sd)
    assert torch.equal(pre2.actor.trunk[0].weight, pre.actor.trunk[0].weight)
    save_snapshot(pre, tmp_path / "s.pt", frames=60)
    ft = finetune_ddpg_agent(read_snapshot(tmp_path / "s.pt"), cfg, device=dev)
    assert next(ft.actor.parameters()).is_cuda
    assert ft.act(np.zeros(6)).shape == (2,)

@pytest.mark.parametrize("setting,resampled", [("auto", True), ("fixed", False)])
def test_diayn_finetuning_redraws_skills_as_urlb(tmp_path, monkeypatch, setting, resampled):
    "URLB's DIAYN fine-tuning redraws a skill every 50 steps (`finetune.skill_resampling=auto` for DDPG); `fixed` keeps skill 0."
    from euclid_nb.run.train import run
    from euclid_nb.core.intrinsic import DIAYN
    pcfg = make_config("smoke", "explore.method=diayn", method="ddpg", domain="walker")
    run(pcfg, tmp_path / "pt", mode="pretrain", progress=False)
    calls = []
    real = DIAYN.sample_skill
    monkeypatch.setattr(DIAYN, "sample_skill", lambda self, *a, **k: calls.append(1) or real(self, *a, **k))
    fcfg = make_config("smoke", "explore.method=diayn", f"finetune.skill_resampling={setting}", method="ddpg", task="walker_walk")
    run(fcfg, tmp_path / "ft", mode="finetune", snapshot=tmp_path / "pt" / "snapshot_400.pt", progress=False)
    assert bool(calls) == resampled, len(calls)
