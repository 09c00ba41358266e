"""Ways to show a plan: JSON for tools, text for terminals, Graphviz for people."""
