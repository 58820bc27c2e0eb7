# tests for raycast/ (added with the raycast issue)
