# collisions is on or off
collisions: maybe
