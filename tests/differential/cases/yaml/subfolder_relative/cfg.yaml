v: from_top
