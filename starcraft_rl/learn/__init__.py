"""The learners: two shared Q-networks (Sec. II-B), Boltzmann exploration (eq. 4), online Sarsa
(eq. 3) and neural-fitted Sarsa (Algorithm 1)."""

LEARNERS = ("sarsa", "nfs")
"""the learners by name: ``sarsa`` (sarsa.py, eq. 3) and ``nfs`` (nfs.py, Algorithm 1); each has its
conf/algo/<name>.yaml, and run/train.py applies the one a run names"""
