"""Obstacles: a shape (signed distance + outward normal, batched) moved by a motion law."""
