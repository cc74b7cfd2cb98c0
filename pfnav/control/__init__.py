"""Control terms: the controller is the sum of named terms, one module per term."""
