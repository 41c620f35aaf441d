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

from starcraft_rl.agent.layout import candidate_blocks, grid_cells_of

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
    sample is masked out of the loss).

    The attack network is an MLP like the evade network, its first layer written here and the rest a
    MultiAgentMLP: a candidate's row is the evade row but for its candidate's entries (``blocks``,
    agent/layout.py candidate_blocks), so its first layer is computed once on the evade row and, for
    each candidate, only on the difference in those 86 of 747 entries. The same function as the MLP on
    every row (up to float rounding; tests/test_ppo.py), with a unit's first layers reading 747 + 86 n
    inputs, not 747 (1 + n), for n enemies.

    ``obs`` is either envs/batched.py's compact observation ([..., agents, d + n_enemies * C], its
    ``compact``) or the PettingZoo environment's rows ([..., agents, 1 + max_units, d], through
    TorchRL's wrapper), which it compacts first."""

    def __init__(self, d: int, n_agents: int, hidden: int, depth: int, n_enemies: int, blocks: tuple[slice, ...]):
        from torchrl.modules import MultiAgentMLP

        super().__init__()
        self.evade = _mlp(d, n_agents, hidden, depth)
        self.attack_in = nn.Linear(d, hidden)
        self.attack = MultiAgentMLP(hidden, 1, n_agents, centralized=False, share_params=True, depth=depth - 1,
                                    num_cells=hidden, activation_class=nn.Tanh)
        self.d = d
        self.blocks = blocks
        self.n_enemies = n_enemies
        """the scenario's enemies: the rows of the slots past them are zero and masked in every step, so
        they are not scored (their logits are 0, never drawn; 3v3 has 3 of 6 slots so)"""

    def forward(self, obs: torch.Tensor, mask: torch.Tensor):
        if obs.dim() > mask.dim():  # rows
            from starcraft_rl.envs.batched import compact

            obs = compact(obs, self.n_enemies, self.blocks)
        d = self.d
        x0 = obs[..., :d]  # [..., agents, inputs]
        evade = self.evade(x0)  # [..., agents, 1]
        # MultiAgentMLP wants the agents second to last: [..., candidates, agents, ...]
        cand = obs[..., d:].unflatten(-1, (self.n_enemies, -1)).transpose(-3, -2)  # [..., n_enemies, agents, C]
        w = self.attack_in.weight
        w_cand = torch.cat([w[:, b] for b in self.blocks], 1)  # [hidden, C]
        first = self.attack_in(x0).unsqueeze(-3) + cand @ w_cand.T  # [..., n_enemies, agents, hidden]
        attack = self.attack(torch.tanh(first)).squeeze(-1).transpose(-1, -2)  # [..., agents, n_enemies]
        empty = evade.new_zeros(*evade.shape[:-1], mask.shape[-1] - 1 - self.n_enemies)
        allowed = mask.clone()
        allowed[..., 0] = True
        return torch.cat([evade, attack, empty], -1), allowed


class StateValue(nn.Module):
    """V of each unit from the evade rows: its own, by one network for all (local), or every unit's, by
    a network of its own (central)."""

    def __init__(self, d: int, n_agents: int, hidden: int, depth: int, central: bool):
        super().__init__()
        self.value = _mlp(d, n_agents, hidden, depth, centralized=central)
        self.d = d

    @property
    def central(self) -> bool:
        return self.value.centralized

    def forward(self, obs: torch.Tensor):
        # the compact observation starts with the evade row (envs/batched.py); rows: row 0
        return self.value(obs[..., 0, :] if obs.shape[-1] == self.d else obs[..., : self.d])


class Modules(NamedTuple):
    actor: nn.Module
    """a ProbabilisticActor: writes (GROUP, "action") and its log-probability"""
    critic: nn.Module
    """a TensorDictModule: writes (GROUP, "state_value")"""
    loss: nn.Module
    """ClipPPOLoss with reduction "none" (its advantages from ``estimate``)"""
    gae: nn.Module
    """TorchRL's GAE on values already in the data (``estimate``)"""


def make_modules(n_agents: int, n_actions: int, d: int, algo, n_enemies: int | None = None) -> Modules:
    """The actor, the critic and the loss for ``n_agents`` units against ``n_enemies`` (default: one
    in every slot), ``n_actions`` = 1 + max_units and ``d`` inputs a row, with ``algo``'s settings
    (LearnerConfig: hidden, ppo_*). The parameters do not depend on the two counts (but for a central
    critic's); they are initialised from torch's global generator: seed it first (run/ppo.py does,
    from the run seed)."""
    from tensordict.nn import TensorDictModule
    from torchrl.modules import MaskedCategorical, ProbabilisticActor
    from torchrl.objectives import ClipPPOLoss
    from torchrl.objectives.value import GAE

    depth = algo.ppo_depth
    n_enemies = n_actions - 1 if n_enemies is None else n_enemies
    blocks = candidate_blocks(grid_cells_of(d, n_actions - 1))
    scores = TensorDictModule(CandidateScores(d, n_agents, algo.hidden, depth, n_enemies, blocks), in_keys=[OBSERVATION, ACTION_MASK],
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
    # no value network in the estimator: estimate() computes the values on the evade rows alone
    gae = GAE(gamma=algo.discount, lmbda=algo.ppo_lambda, value_network=None)
    gae.set_keys(reward=REWARD, value=(GROUP, "state_value"), done=(GROUP, "done"), terminated=(GROUP, "terminated"),
                 advantage=ADVANTAGE, value_target=(GROUP, "value_target"))
    return Modules(actor, critic, loss, gae)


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
        self.scores = actor.module[0].module  # CandidateScores, in the TensorDictModule writing the logits
        self.generators: list[torch.Generator] = []

    def reset(self, seeds: list[int]) -> None:
        """One generator per game slot, seeded with ``seeds`` (run/ppo.py: from (seed, game))."""
        self.generators = [torch.Generator().manual_seed(s) for s in seeds]

    def __call__(self, td):
        from torchrl.modules import MaskedCategorical

        # the scores of the units in the game only (packed as in update: a unit's scores are its rows'
        # alone); a unit out of the game scores 0 everywhere, and its draw is masked out of the loss
        obs, mask, present = td.get(OBSERVATION), td.get(ACTION_MASK), td.get(PRESENT)
        n_agents, n_actions = mask.shape[-2:]
        take, n = _packing(present)
        logits = obs.new_zeros(mask.shape)
        if n:
            k = present.dim() - 1  # the entries' dimensions: [(games,) agents]
            rows = obs.flatten(0, k)[take].unflatten(0, (-1, n_agents))
            part, _ = self.scores(rows, mask.flatten(0, k)[take].unflatten(0, (-1, n_agents)))
            logits.view(-1, n_actions)[take[:n]] = part.flatten(0, -2)[:n]
        allowed = mask.clone()
        allowed[..., 0] = True  # CandidateScores' rule
        td.set((GROUP, "logits"), logits)
        td.set((GROUP, "allowed"), allowed)
        lead = logits.shape[:-2]  # (games,) from envs/batched.py, () from one game
        noise = torch.stack([torch.rand(logits.shape[-2:], generator=g) for g in self.generators])
        noise = noise.reshape(*lead, *logits.shape[-2:]) if lead else noise[0]
        gumbel = -torch.log(-torch.log(noise.clamp(min=torch.finfo(noise.dtype).tiny)))
        action = (logits.masked_fill(~allowed, float("-inf")) + gumbel).argmax(-1)
        td.set((GROUP, "action"), action)
        td.set((GROUP, "sample_log_prob"), MaskedCategorical(logits=logits, mask=allowed).log_prob(action))
        return td


def _packing(present: torch.Tensor) -> tuple[torch.Tensor, int]:
    """Indices into the flattened entries of ``present`` (bool, [..., agents]) that pack its true ones
    ``agents`` to a row: theirs in order, then copies of the first to fill the last row; and how many
    are real (0: none, and no indices)."""
    n_agents = present.shape[-1]
    idx = present.flatten().nonzero().squeeze(-1)
    n = idx.numel()
    pad = (-n) % n_agents if n else 0
    return torch.cat([idx, idx[:1].expand(pad)]), n


def decisions(data) -> torch.Tensor:
    """Where a unit decided: alive going into the step and not busy (bool, the group's batch shape)."""
    return data.get(PRESENT) & (data.get(BUSY) < 0.5)


def _masked_mean(x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    x = x.reshape(mask.shape)
    return (x * mask).sum() / mask.sum().clamp(min=1)


def estimate(modules: Modules, data) -> None:
    """GAE (TorchRL's) on ``data`` (as ``update`` takes it): the critic's values of every step's
    observation and of the next, then the advantages and value targets, all written into the group.
    The values are computed here, on the evade rows the critic reads, because TorchRL's estimator with
    a value network stacks every observation with the next one to call the critic once: a copy of the
    batch's largest tensor, which cost a fifth of an update (benchmarks/ppo.py)."""
    value = modules.critic.module  # StateValue: reads row 0 of the observation it is given
    with torch.no_grad():
        data.set((GROUP, "state_value"), value(data.get(OBSERVATION)))
        data.set(("next", GROUP, "state_value"), value(data.get(("next", *OBSERVATION))))
        modules.gae(data)


def _samples(modules: Modules, data):
    """The update's samples from ``data`` (as ``update`` takes it): the group's entries of live units,
    with their masks "_live" and "_deciding", as a TensorDict of batch [rows] whose group has batch
    [rows, agents]. With a local critic every network reads one unit's rows alone and shares its
    parameters across units, so the live entries are packed ``agents`` to a row, whoever they belong
    to (the last row padded with copies of the first, masked): a third of a 6v6 batch's entries are
    of dead units, which the loss leaves out anyway. A central critic reads a step's units together,
    so then the rows are the steps in which a game had a unit alive (a batch of games in one rollout
    runs until its longest game ends), dead units' entries masked. (So with ``ppo_minibatches`` > 1 a
    local critic's minibatch is a random set of units' samples, across steps and games, as in MAPPO's
    shuffled samples; a central critic's is a random set of steps.)"""
    from tensordict import TensorDict

    group, present = data.get(GROUP), data.get(PRESENT)
    n_agents = present.shape[-1]
    if modules.critic.module.central:
        keep = present.any(-1)  # [T, (games,)]
        group, deciding = group[keep], decisions(data)[keep]  # [steps, agents]
        live = group.get("mask")
    else:
        idx, n = _packing(present)
        # (index_select: a row copy, where TensorDict's indexing takes the slower path of advanced indexing)
        group = group.reshape(-1).apply(lambda x: x.index_select(0, idx), batch_size=[idx.numel()])
        live = torch.arange(idx.numel()) < n
        deciding = decisions(data).flatten()[idx] & live
        rows = idx.numel() // n_agents
        group, live, deciding = group.reshape(rows, n_agents), live.reshape(rows, n_agents), deciding.reshape(rows, n_agents)
    return TensorDict({GROUP: group, "_live": live, "_deciding": deciding}, batch_size=group.batch_size[:1])


def update(modules: Modules, optimizer: torch.optim.Optimizer, data, algo, generator: torch.Generator) -> None:
    """PPO on ``data``, whole episodes concatenated along time (a TensorDict of batch [T] from
    TorchRL's rollouts; the group's batch [T, agents], or [T, games, agents] from envs/batched.py):
    GAE once, then ``algo.ppo_epochs`` passes over ``algo.ppo_minibatches`` minibatches of the live
    units' samples (``_samples``; drawn by ``generator``), each an Adam step on the masked loss, the
    gradient clipped to ``algo.ppo_max_grad_norm``; the advantages normalised over the deciding
    samples."""
    loss = modules.loss
    estimate(modules, data)
    samples = _samples(modules, data)
    group, deciding = samples.get(GROUP), samples.get("_deciding")
    adv = group.get("advantage")  # [rows, agents, 1]
    flat = adv.squeeze(-1)[deciding]
    if flat.numel() > 1:
        group.set("advantage", (adv - flat.mean()) / (flat.std() + 1e-8))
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
