"""A literate, tested reproduction of EUCLID (Yuan et al., ICLR 2023): model-based unsupervised RL with a multi-choice dynamics model

Modules:

- `euclid_nb.agent`: The acting and learning halves of TD-MPC (from scratch) and EUCLID (reward-free pre-training with H phases, zero-shot head selection, fine-tuning), on the shared TOLD, planner, diversity and intrinsic-reward pieces.
- `euclid_nb.buffer`: Episodic replay in preallocated tensors: a ring of transitions, uniform sub-trajectory windows that never cross an episode boundary, per-transition tags (the pre-training phase that collected them) and named extras.
- `euclid_nb.ddpg`: URLB's DDPG agent on states, pre-trained with an intrinsic reward (Disagreement, APT, DIAYN, CIC) and fine-tuned on the task reward: the model-free baselines EUCLID is compared with.
- `euclid_nb.demo`: The README's main job: pre-train EUCLID (Disagreement) on walker, fine-tune it on walker_stand, and compare with TD-MPC trained from scratch with the same fine-tuning frames. Prints a table and saves a figure.
- `euclid_nb.envs`: The URLB task suite (walker, quadruped, jaco) and EUCLID's humanoid extension, as `dm_env` environments with flat float32 observations, actions in $[-1, 1]$ and EUCLID's action repeat.
- `euclid_nb.loop_agent`: What the training loop asks of an agent: the base class that EUCLID's agent (`euclid_nb.agent`) and URLB's DDPG agent (`euclid_nb.ddpg`) both extend, with a hook for every decision a method makes, so that the loop and neither agent module depend on each other.
- `euclid_nb.multihead`: EUCLID's multi-choice dynamics model: one shared backbone, H prediction heads evaluated in one batched matmul, and a head per sample so that a batch mixing pre-training phases trains each head on its own phase's data.
- `euclid_nb.render`: `euclid render RUN_DIR`: a run's trained agent acting noise-free from its checkpoint beside a uniform-random policy on the same task and initial state, with each one's return so far written on every frame, as a GIF.
- `euclid_nb.results`: The run store: every run folder under `results/` (its `config.json` and `eval.csv`) as one table, summaries with their budgets, normalized scores, and the plots that `figures/` is rendered from.
- `euclid_nb.rundir`: One process owns a run folder; every file in it is written whole or not at all; a run killed at any moment resumes with the same command, or starts again cleanly when nothing durable was written yet.
- `euclid_nb.snapshot`: A pre-training snapshot of any agent: one format with a `kind` (`euclid` or `ddpg`), one validator, one reader that loads a file once, and the fine-tuning agent built from it by the kind's own code.
- `euclid_nb.sweep`: An experiment's runs declared once in a manifest (`experiments/*.toml`), and `euclid sweep`, which runs them on a local process pool: pre-training before the fine-tuning that starts from it, finished runs skipped, killed or failed ones resumed or retried, never dropped.
- `euclid_nb.sweep_ray`: `euclid sweep MANIFEST --backend ray`: the manifest, runs, folders and summary of the local process pool, each run a Ray task on a cluster, so that an experiment which outgrows one machine changes one flag.
- `euclid_nb.testing`: What the notebooks' tests and `tests/` share: the custom tasks' rewards recomputed from the raw MuJoCo state, and a toy world model for the planner.
- `euclid_nb.told`: TD-MPC's task-oriented latent dynamics model with EUCLID's multi-head dynamics: encoder, latent dynamics, reward, twin Q and policy; the TOLD loss over a sub-trajectory, the target network and the DDPG-style policy update.
- `euclid_nb.train`: TD-MPC from scratch, EUCLID's reward-free pre-training and its fine-tuning with zero-shot head selection: one loop, with evaluation, logs, snapshots, checkpoints and exact resume.
- `euclid_nb.zero_shot`: Each prediction head's zero-shot return on each downstream task of its domain (the paper's RQ4(a), Fig. 6a), with the CLI command `euclid zero-shot` and the heat map that `figures/` shows."""

__version__ = "0.1.0"
