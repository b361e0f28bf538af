# tests for dem
