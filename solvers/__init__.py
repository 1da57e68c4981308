"""Pure numerics: numpy, scipy and cvxpy only. No web, no database, no files."""
