"""The experiment and benchmark harness: the paper's reproduction, its report, the
benches, the demo building and the campus generator. May import every layer below."""
