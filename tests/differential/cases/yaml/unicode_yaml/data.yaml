name: größe ✓
