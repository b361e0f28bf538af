# tests for closures
