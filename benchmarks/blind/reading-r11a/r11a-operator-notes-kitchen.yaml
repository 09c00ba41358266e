name: r11a-operator-notes-kitchen
batch: "reading-r11a"
style: "operator-notes"
description: >
  Kitchen island, 9 items counting the lid. Back row, L to R: olive oil bottle (approx
  3/4 full), pepper mill, salt mill. Front left: chopping board, 1 onion on it, whole,
  unpeeled. Front right: saucepan with lid on, contents unknown. Between board and
  saucepan: wooden spoon. Far right edge, mid: kitchen timer, running.
requests:
  - text: "the onion"
    targets: [onion-1]
  - text: "pass the salt"
    targets: [saltmill-1]
  - text: "one of the mills"
    targets: [peppermill-1, saltmill-1]
  - text: "the saucepan"
    targets: [saucepan-1]
  - text: "something to stir with"
    targets: [spoon-1]
  - text: "the timer"
    targets: [timer-1]
objects:
  - id: bottle-1
    category: bottle
    position: [-0.3, 0.65, 0.13]
    contents: olive oil
    state: 3/4 full
  - id: peppermill-1
    category: pepper mill
    position: [-0.1, 0.65, 0.09]
  - id: saltmill-1
    category: salt mill
    position: [0.08, 0.65, 0.09]
  - id: board-1
    category: chopping board
    position: [-0.3, 0.2, 0.01]
  - id: onion-1
    category: onion
    position: [-0.3, 0.2, 0.055]
    rests_on: board-1
    state: whole
    skin: unpeeled
  - id: saucepan-1
    category: saucepan
    position: [0.3, 0.2, 0.06]
  - id: lid-1
    category: lid
    position: [0.3, 0.2, 0.125]
    rests_on: saucepan-1
  - id: spoon-1
    category: spoon
    position: [0.0, 0.18, 0.01]
    material: wooden
  - id: timer-1
    category: timer
    position: [0.58, 0.4, 0.03]
    kind: kitchen
    state: running
