# crossing: robot 0 crosses the field among moving robots (providers as in Default/).
