a: !!python/name:os.system
