name: r12a-operator-notes-lab
batch: "reading-r12a"
style: "operator-notes"
description: >
  Bench state at 14:05. Front row, left to right: 250 ml beaker (empty), 250 ml
  beaker (approx. 100 ml clear liquid), graduated cylinder. Back left: hot
  plate, OFF, nothing on it. Back centre: rack holding 4 test tubes, numbered
  1-4 from the left; tubes 1 and 2 stoppered, 3 and 4 open. Right side, front:
  pipette lying flat. Right side, back: wash bottle.
requests:
  - text: hand me the empty beaker
    targets: [beaker-1]
  - text: a beaker
    targets: [beaker-1, beaker-2]
  - text: give me one of the open test tubes
    targets: [tube-3, tube-4]
  - text: test tube 2
    targets: [tube-2]
  - text: the pipette
    targets: [pipette-1]
  - text: pass the thermometer
    targets: []
objects:
  - id: beaker-1
    category: beaker
    position: [-0.3, 0.12, 0.05]
    volume: 250 ml
    state: empty
  - id: beaker-2
    category: beaker
    position: [-0.12, 0.12, 0.05]
    volume: 250 ml
    contents: clear liquid
  - id: cylinder-1
    category: graduated cylinder
    position: [0.05, 0.12, 0.1]
  - id: hotplate-1
    category: hot plate
    position: [-0.38, 0.6, 0.04]
    state: "off"
  - id: rack-1
    category: test tube rack
    position: [0.0, 0.6, 0.04]
  - id: tube-1
    category: test tube
    position: [-0.06, 0.6, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-2
    category: test tube
    position: [-0.02, 0.6, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-3
    category: test tube
    position: [0.02, 0.6, 0.07]
    in: rack-1
    state: open
  - id: tube-4
    category: test tube
    position: [0.06, 0.6, 0.07]
    in: rack-1
    state: open
  - id: pipette-1
    category: pipette
    position: [0.42, 0.12, 0.01]
  - id: washbottle-1
    category: wash bottle
    position: [0.42, 0.6, 0.09]
