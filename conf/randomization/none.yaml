# No domain randomisation: every robot runs the nominal model.
enabled: false
