a: !degrees "python.list(python.map(python.vars, [python.type]))[0]['__subclasses__']"
