arm:
  joints:
    - name: j1
      limit: 1.5
    - name: j2
      limit: 2
