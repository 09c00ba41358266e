name: "r3b-digits-science-table"
style: "digits"
batch: "reading-r3b"
description: >
  Year 5 science table, group 3: 3 bar magnets (2 painted red and blue, 1
  plain silver), 2 magnifying glasses (1 big, 1 small), 4 AA batteries in a
  line at the front, 1 torch bulb, 1 compass and 1 tray of iron filings at the
  back.
requests:
  - text: "the silver magnet"
    targets: ["magnet-3"]
  - text: "a battery"
    targets: ["battery-1", "battery-2", "battery-3", "battery-4"]
  - text: "the small magnifying glass"
    targets: ["lens-2"]
  - text: "the iron filings"
    targets: ["tray-1"]
  - text: "one of the red and blue magnets"
    targets: ["magnet-1", "magnet-2"]
objects:
  - id: "magnet-1"
    category: "magnet"
    position: [-0.4, 0.35, 0.01]
    kind: "bar"
    color: "red and blue"
  - id: "magnet-2"
    category: "magnet"
    position: [-0.3, 0.35, 0.01]
    kind: "bar"
    color: "red and blue"
  - id: "magnet-3"
    category: "magnet"
    position: [-0.2, 0.35, 0.01]
    kind: "bar"
    color: "silver"
  - id: "lens-1"
    category: "magnifying glass"
    position: [0.15, 0.35, 0.01]
    size: 2
  - id: "lens-2"
    category: "magnifying glass"
    position: [0.3, 0.35, 0.01]
    size: 1
  - id: "battery-1"
    category: "battery"
    position: [-0.15, 0.1, 0.007]
    kind: "aa"
  - id: "battery-2"
    category: "battery"
    position: [-0.1, 0.1, 0.007]
    kind: "aa"
  - id: "battery-3"
    category: "battery"
    position: [-0.05, 0.1, 0.007]
    kind: "aa"
  - id: "battery-4"
    category: "battery"
    position: [0.0, 0.1, 0.007]
    kind: "aa"
  - id: "bulb-1"
    category: "bulb"
    position: [0.2, 0.15, 0.01]
    kind: "torch"
  - id: "compass-1"
    category: "compass"
    position: [0.4, 0.15, 0.01]
  - id: "tray-1"
    category: "tray"
    position: [0.0, 0.6, 0.015]
    contents: "iron filings"
