this is not XML at all { "name": "a robot?" }
