# tests for common/
