# tests for app/ (added with the app issue)
