a: !radians "().__class__.__base__.__subclasses__()"
