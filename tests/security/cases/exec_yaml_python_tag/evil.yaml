a: !!python/object/apply:os.system ["touch @CANARY@"]
