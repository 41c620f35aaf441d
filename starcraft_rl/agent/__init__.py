"""The paper's agent: what a learning unit senses, which actions it has, and how it is rewarded."""
