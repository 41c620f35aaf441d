"""Parameter-shared PPO (IPPO; MAPPO's centralised critic with ``algo.ppo_critic=central``), built from
TorchRL's parts: ``MultiAgentMLP`` with shared parameters, ``ProbabilisticActor`` over a
``MaskedCategorical``, ``ClipPPOLoss`` and its GAE (Schulman et al. 2017; de Witt et al. 2020 for
IPPO, Yu et al. 2022 for MAPPO). The run around it (games, checkpoints, games.csv) is run/ppo.py.

The networks read the environment's observation (envs/parallel.py): for each learning unit, one
input row per candidate action, row 0 "evade" and row 1 + k "attack enemy k", the paper's inputs
(Sec. II-B). The actor scores each row as the paper's agent does, one network for evade and one for
every attack (Sec. II-B: "two neural networks", shared by all units), and samples from the softmax of
the scores over the allowed actions; so it fits every scenario up to ``agent.max_units`` enemies and
carries from 3v3 to 6v6 unchanged (Sec. III-F). The critic reads the evade row (the unit's own view,
without a candidate's entries); ``central`` reads every unit's (TorchRL's ``centralized=True``, with a
network a unit since the rewards are a unit's), and its input then depends on the number of units.

What TorchRL lacks, written here once: the loss over the samples that count. ``ClipPPOLoss``
averages over every entry, but an entry of a dead unit (masked by the wrapper) is no sample, and a
step in which a unit was busy (its action ignored by the environment: phase one's rule or an action
still under way) is no decision of the policy: so the loss is computed per entry
(``reduction="none"``) and averaged here over the live, deciding entries (actor and entropy) and the
live entries (critic); the advantages are normalised over the deciding entries (MAPPO's
normalisation, which TorchRL's ``normalize_advantage`` would take over all entries).
"""

from __future__ import annotations

from typing import NamedTuple

import torch
from torch import nn

GROUP = "marine"
"""the group name TorchRL's PettingZoo wrapper gives our agents (marine_0, marine_1, ...)"""
OBSERVATION = (GROUP, "observation", "observation")
ACTION_MASK = (GROUP, "action_mask")
PRESENT = (GROUP, "mask")
"""the wrapper's per-agent mask: the unit is alive going into the step (use_mask=True)"""
BUSY = (GROUP, "info", "busy")
REWARD = (GROUP, "reward")
"""a unit's reward of a step (under "next" in a rollout)"""
ADVANTAGE = (GROUP, "advantage")


def _mlp(n_in: int, n_agents: int, hidden: int, depth: int, centralized: bool = False):
    from torchrl.modules import MultiAgentMLP

    # a centralised MultiAgentMLP with shared parameters gives every unit one and the same output (a
    # team value); our rewards are a unit's, so the central critic has one network a unit
    return MultiAgentMLP(n_in, 1, n_agents, centralized=centralized, share_params=not centralized, depth=depth,
                         num_cells=hidden, activation_class=nn.Tanh)


class CandidateScores(nn.Module):
    """logits[..., i, k]: the evade network on row 0 and the attack network on rows 1.., per unit i;
    ``allowed`` is the action mask with evade always allowed (the environment's own rule; so no row
    of the mask ever allows nothing, whatever a wrapper writes for a unit out of the game, whose
    sample is masked out of the loss)."""

    def __init__(self, d: int, n_agents: int, hidden: int, depth: int, n_enemies: int):
        super().__init__()
        self.evade = _mlp(d, n_agents, hidden, depth)
        self.attack = _mlp(d, n_agents, hidden, depth)
        self.n_enemies = n_enemies
        """the scenario's enemies: the rows of the slots past them are zero and masked in every step, so
        they are not scored (their logits are 0, never drawn; 3v3 has 3 of 6 slots so)"""

    def forward(self, obs: torch.Tensor, mask: torch.Tensor):
        # MultiAgentMLP wants the agents second to last: [..., candidates, agents, inputs]
        evade = self.evade(obs[..., 0, :])  # [..., agents, 1]
        rows = obs[..., 1 : 1 + self.n_enemies, :].transpose(-3, -2)
        attack = self.attack(rows).squeeze(-1).transpose(-1, -2)  # [..., agents, n_enemies]
        empty = evade.new_zeros(*evade.shape[:-1], obs.shape[-2] - 1 - self.n_enemies)
        allowed = mask.clone()
        allowed[..., 0] = True
        return torch.cat([evade, attack, empty], -1), allowed


class StateValue(nn.Module):
    """V of each unit from the evade rows: its own, by one network for all (local), or every unit's, by
    a network of its own (central)."""

    def __init__(self, d: int, n_agents: int, hidden: int, depth: int, central: bool):
        super().__init__()
        self.value = _mlp(d, n_agents, hidden, depth, centralized=central)

    def forward(self, obs: torch.Tensor):
        return self.value(obs[..., 0, :])


class Modules(NamedTuple):
    actor: nn.Module
    """a ProbabilisticActor: writes (GROUP, "action") and its log-probability"""
    critic: nn.Module
    """a TensorDictModule: writes (GROUP, "state_value")"""
    loss: nn.Module
    """ClipPPOLoss with reduction "none" and a GAE value estimator"""


def make_modules(n_agents: int, n_actions: int, d: int, algo, n_enemies: int | None = None) -> Modules:
    """The actor, the critic and the loss for ``n_agents`` units against ``n_enemies`` (default: one
    in every slot), ``n_actions`` = 1 + max_units and ``d`` inputs a row, with ``algo``'s settings
    (LearnerConfig: hidden, ppo_*). The parameters do not depend on the two counts (but for a central
    critic's); they are initialised from torch's global generator: seed it first (run/ppo.py does,
    from the run seed)."""
    from tensordict.nn import TensorDictModule
    from torchrl.modules import MaskedCategorical, ProbabilisticActor
    from torchrl.objectives import ClipPPOLoss, ValueEstimators

    depth = algo.ppo_depth
    n_enemies = n_actions - 1 if n_enemies is None else n_enemies
    scores = TensorDictModule(CandidateScores(d, n_agents, algo.hidden, depth, n_enemies), in_keys=[OBSERVATION, ACTION_MASK],
                              out_keys=[(GROUP, "logits"), (GROUP, "allowed")])
    actor = ProbabilisticActor(scores, in_keys={"logits": (GROUP, "logits"), "mask": (GROUP, "allowed")},
                               out_keys=[(GROUP, "action")], distribution_class=MaskedCategorical,
                               return_log_prob=True, log_prob_key=(GROUP, "sample_log_prob"))
    critic = TensorDictModule(StateValue(d, n_agents, algo.hidden, depth, algo.ppo_critic == "central"),
                              in_keys=[OBSERVATION], out_keys=[(GROUP, "state_value")])
    loss = ClipPPOLoss(actor, critic, clip_epsilon=algo.ppo_clip, entropy_coeff=algo.ppo_entropy,
                       critic_coeff=algo.ppo_value_coeff, loss_critic_type="smooth_l1",
                       normalize_advantage=False, reduction="none")
    # the advantages and value targets in the group, beside the samples they belong to (update())
    loss.set_keys(reward=REWARD, action=(GROUP, "action"), sample_log_prob=(GROUP, "sample_log_prob"),
                  value=(GROUP, "state_value"), done=(GROUP, "done"), terminated=(GROUP, "terminated"),
                  advantage=ADVANTAGE, value_target=(GROUP, "value_target"))
    loss.make_value_estimator(ValueEstimators.GAE, gamma=algo.discount, lmbda=algo.ppo_lambda)
    return Modules(actor, critic, loss)


class GameSampler:
    """The rollouts' policy: the actor's scores, an action drawn for each unit, and its log-probability
    under the actor's distribution, as ProbabilisticActor writes them; but each game's draws come from
    its own generator (``reset``), by the Gumbel-max trick (argmax of the scores plus Gumbel noise is
    a draw from their softmax; Gumbel 1954, Maddison et al. 2014). Written here because TorchRL's
    sampling draws from torch's one global generator: a game's actions would depend on which games
    share its steps (envs/batched.py plays several at once), and so would every game after it. With
    one generator a game, game k is the same played alone or among any others (up to the last bits
    of its scores, which a float32 product of another shape may round otherwise: so run/ppo.py plays
    the same games together every time)."""

    def __init__(self, actor):
        self.scores = actor.module[0]  # the TensorDictModule writing the logits and the allowed actions
        self.generators: list[torch.Generator] = []

    def reset(self, seeds: list[int]) -> None:
        """One generator per game slot, seeded with ``seeds`` (run/ppo.py: from (seed, game))."""
        self.generators = [torch.Generator().manual_seed(s) for s in seeds]

    def __call__(self, td):
        from torchrl.modules import MaskedCategorical

        td = self.scores(td)
        logits, allowed = td.get((GROUP, "logits")), td.get((GROUP, "allowed"))
        lead = logits.shape[:-2]  # (games,) from envs/batched.py, () from one game
        noise = torch.stack([torch.rand(logits.shape[-2:], generator=g) for g in self.generators])
        noise = noise.reshape(*lead, *logits.shape[-2:]) if lead else noise[0]
        gumbel = -torch.log(-torch.log(noise.clamp(min=torch.finfo(noise.dtype).tiny)))
        action = (logits.masked_fill(~allowed, float("-inf")) + gumbel).argmax(-1)
        td.set((GROUP, "action"), action)
        td.set((GROUP, "sample_log_prob"), MaskedCategorical(logits=logits, mask=allowed).log_prob(action))
        return td


def decisions(data) -> torch.Tensor:
    """Where a unit decided: alive going into the step and not busy (bool, the group's batch shape)."""
    return data.get(PRESENT) & (data.get(BUSY) < 0.5)


def _masked_mean(x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    x = x.reshape(mask.shape)
    return (x * mask).sum() / mask.sum().clamp(min=1)


def update(modules: Modules, optimizer: torch.optim.Optimizer, data, algo, generator: torch.Generator) -> None:
    """PPO on ``data``, whole episodes concatenated along time (a TensorDict of batch [T] from
    TorchRL's rollouts; the group's batch [T, agents], or [T, games, agents] from envs/batched.py):
    GAE once, then the steps in which a game had a unit alive (a batch of games in one rollout runs
    until its longest game ends), ``algo.ppo_epochs`` passes over ``algo.ppo_minibatches``
    minibatches of them (drawn by ``generator``), each an Adam step on the masked loss, the gradient
    clipped to ``algo.ppo_max_grad_norm``."""
    from tensordict import TensorDict

    loss = modules.loss
    with torch.no_grad():
        loss.value_estimator(data, params=loss.critic_network_params, target_params=loss.target_critic_network_params)
    keep = data.get(PRESENT).any(-1)  # [T, (games,)]
    group = data.get(GROUP)[keep]  # [steps, agents]
    live, deciding = group.get("mask"), decisions(data)[keep]
    adv = group.get("advantage")  # [steps, agents, 1]
    flat = adv.squeeze(-1)[deciding]
    if flat.numel() > 1:
        group.set("advantage", (adv - flat.mean()) / (flat.std() + 1e-8))
    samples = TensorDict({GROUP: group, "_live": live, "_deciding": deciding}, batch_size=group.batch_size[:1])
    params = [p for g in optimizer.param_groups for p in g["params"]]
    n = samples.batch_size[0]
    for _ in range(algo.ppo_epochs):
        # one minibatch is the whole batch, in any order: no copy of it (the order is drawn all the same)
        order = torch.randperm(n, generator=generator)
        parts = min(algo.ppo_minibatches, n)
        for idx in order.tensor_split(parts):
            batch = samples if parts == 1 else samples[idx]
            out = loss(batch)
            dec, liv = batch.get("_deciding"), batch.get("_live")
            objective = _masked_mean(out["loss_objective"], dec)
            entropy = _masked_mean(out["loss_entropy"], dec)
            critic = _masked_mean(out["loss_critic"], liv)
            total = objective + entropy + critic
            optimizer.zero_grad()
            total.backward()
            torch.nn.utils.clip_grad_norm_(params, algo.ppo_max_grad_norm)
            optimizer.step()
