# The defaults of METHOD.md.
kernel: { type: fvpAsin }
