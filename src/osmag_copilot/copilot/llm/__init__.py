"""The copilot modules asked through an LLM: backends, the map as the model reads it, and the
checked answers (JSON schema, known areas only, the offline rules as the fallback)."""
