a: from_arg
