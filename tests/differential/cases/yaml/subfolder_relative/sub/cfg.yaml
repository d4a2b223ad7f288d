v: from_sub
