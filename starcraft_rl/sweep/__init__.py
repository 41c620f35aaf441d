"""The paper's experiments as one planned, printed, resumable sweep of ``scrl train`` runs."""
