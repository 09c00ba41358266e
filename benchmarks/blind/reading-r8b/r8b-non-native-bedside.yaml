name: r8b-non-native-bedside
batch: "reading-r8b"
style: "non-native"
description: >
  At my bedside table I am keeping the lamp (is switched off), my glasses in
  the case, an alarm clock very old what is ringing too loud, and the book I
  read now, is Russian novel, with bookmark inside of it. Also there is glass
  of water, half. And hand cream and one charger for phone, white colour.
requests:
  - text: my glasses
    targets: [glasses-1]
  - text: the glasses case
    targets: [case-1]
  - text: the book I'm reading
    targets: [book-1]
  - text: the water
    targets: [glass-1]
  - text: the alarm clock
    targets: [clock-1]
  - text: hand me the charger
    targets: [charger-1]
objects:
  - id: lamp-1
    category: lamp
    state: switched off
    position: [-0.15, 0.3, 0.2]
  - id: case-1
    category: glasses case
    position: [0.1, 0.15, 0.02]
  - id: glasses-1
    category: glasses
    in: case-1
    position: [0.1, 0.15, 0.02]
  - id: clock-1
    category: alarm clock
    age: very old
    position: [0.15, 0.3, 0.05]
  - id: book-1
    category: book
    kind: russian novel
    position: [0.0, 0.1, 0.02]
  - id: bookmark-1
    category: bookmark
    in: book-1
    position: [0.0, 0.1, 0.02]
  - id: glass-1
    category: glass
    contents: water
    state: half
    position: [-0.12, 0.1, 0.05]
  - id: hand-cream-1
    category: hand cream
    position: [0.18, 0.08, 0.03]
  - id: charger-1
    category: charger
    color: white
    kind: phone
    position: [-0.2, 0.08, 0.01]
