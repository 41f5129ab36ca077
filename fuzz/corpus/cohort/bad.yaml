name: c
groups: []
