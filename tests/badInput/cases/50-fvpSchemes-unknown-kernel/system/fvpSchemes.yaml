# there is no 'gauss' kernel
kernel: { type: gauss }
