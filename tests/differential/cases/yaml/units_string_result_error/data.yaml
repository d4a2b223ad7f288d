a: !meters "'abc'"
