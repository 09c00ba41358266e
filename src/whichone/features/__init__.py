"""Features: what a question can be about, always relative to the candidates in play."""
