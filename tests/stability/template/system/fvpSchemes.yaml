timeStep: { courant: @COURANT@ }
