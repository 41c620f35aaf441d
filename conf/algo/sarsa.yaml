# scrl train algo=sarsa: online Sarsa (eq. 3), the networks updated after every game.
# Every value not set here is LearnerConfig's default (Table I).
name: sarsa
