machine: {name: x}
