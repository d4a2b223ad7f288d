a: !degrees 90 +
