a: !degrees foo
