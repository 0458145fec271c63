"""Renderers of results: findings as text or JSON, plots, HTML, video."""
