# there is no 'gmres'
pressure: { type: gmres }
