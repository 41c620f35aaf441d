# @package _global_
# scrl train algo=ppo: parameter-shared PPO from TorchRL (learn/ppo.py), a modern baseline beside the
# paper's learners. Every value not set here is LearnerConfig's default; its ppo_* defaults are the
# MAPPO paper's SMAC settings (Yu et al. 2022, Appendix), each named in starcraft_rl/config.py.
# A global file (it sets a key of agent: as well as algo:): algo=ppo picks both.
algo:
  name: ppo
  hidden: 64            # MAPPO: 64 units a layer (ppo_depth: 2 layers)
  learning_rate: 0.0005 # MAPPO on SMAC: 5e-4, Adam (eps 1e-5)
  discount: 0.99        # MAPPO on SMAC: gamma 0.99, a step of ppo_decision_interval frames
agent:
  # The win, loss or timeout reward to every unit that decided (AgentConfig.end_reward), not the
  # paper's living units only (Sec. III-D2): under the paper's rule a game lost with every blue unit
  # dead pays its loss reward to no one, and PPO (0.99 a step ahead) then won less and less as it
  # trained at 6v6 against builtin (results/baselines/end_reward: seeds 11 and 12,
  # not the reported ones, 10,000 games: 4.4 % and 0.2 % of the last 2,000 games, against 33.6 % and
  # 22.6 % with this rule). Through the environment it reaches the units in the game's last step
  # (envs/parallel.py). The paper's learners keep its rule.
  end_reward: all
