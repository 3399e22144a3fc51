"""Studies: each a function that its docs page's script and the tests call."""
