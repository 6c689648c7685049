"""Measurement campaigns: an embedded results store and the analyses of Paper E on top."""
