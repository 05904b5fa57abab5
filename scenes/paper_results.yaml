# Runtimes reported by Dornhege et al., "Integrating Symbolic and Geometric Planning for Mobile
# Manipulation" (Tables I and II): mean and standard deviation in seconds, Intel Core2Duo E6400,
# one core, 32-bit Linux. `attache-cli batch --format md` prints them beside our figures; keys are
# the problem files' names in scenes/tables and scenes/dexterity.
machine: "Intel Core2Duo E6400, 2 GB RAM, one core (paper)"
tables:                    # Table I: [mean, std]
  class1-01: [3.48, 1.23]
  class1-02: [6.08, 3.49]
  class1-03: [3.44, 1.61]
  class1-04: [1.47, 0.12]
  class1-05: [3.77, 0.97]
  class1-06: [3.98, 3.01]
  class1-07: [4.75, 2.36]
  class1-08: [5.27, 2.71]
  class1-09: [63.83, 7.67]
  class1-10: [5.66, 7.50]
  class1-11: [12.48, 14.74]
  class1-12: [3.30, 0.96]
  class1-13: [5.80, 2.40]
  class2-01: [24.32, 8.63]
  class2-02: [24.95, 9.25]
  class2-03: [91.87, 14.01]
  class2-04: [30.26, 9.74]
  class3-01: [37.33, 6.85]
  class3-02: [15.50, 2.52]
  class3-03: [78.55, 45.61]
dexterity:                 # Table II: without / with the vertical board, [mean, std]
  dexterity-01: {without: [0.06, 0.01], with: [0.06, 0.01]}
  dexterity-02: {without: [0.06, 0.00], with: [0.06, 0.00]}
  dexterity-03: {without: [0.17, 0.01], with: [59.46, 41.92]}
  dexterity-04: {without: [0.17, 0.00], with: [67.96, 46.87]}
  dexterity-05: {without: [11.22, 9.50], with: [207.66, 143.61]}
  dexterity-06: {without: [0.12, 0.01], with: [0.12, 0.00]}
  dexterity-07: {without: [0.39, 0.01], with: [0.12, 0.00]}
  dexterity-08: {without: [0.23, 0.00], with: [0.24, 0.01]}
  dexterity-09: {without: [0.23, 0.01], with: [0.24, 0.00]}
  dexterity-10: {without: [1.51, 0.01], with: [162.00, 52.99]}
  dexterity-11: {without: [54.79, 21.00], with: [978.35, 1105.81]}
