# scrl train algo=ppo: parameter-shared PPO from TorchRL (learn/ppo.py), a modern baseline beside the
# paper's learners. Every value not set here is LearnerConfig's default; its ppo_* defaults are the
# MAPPO paper's SMAC settings (Yu et al. 2022, Appendix), each named in starcraft_rl/config.py.
name: ppo
hidden: 64            # MAPPO: 64 units a layer (ppo_depth: 2 layers)
learning_rate: 0.0005 # MAPPO on SMAC: 5e-4, Adam (eps 1e-5)
discount: 0.99        # MAPPO on SMAC: gamma 0.99, a step of ppo_decision_interval frames
