name: r11b-digits-electronics
batch: "reading-r11b"
style: "digits"
description: >
  Electronics corner of the workbench. Soldering station back left, 4 resistors loose in
  front of it. 1 breadboard in the middle with 3 green LEDs lying beside it (not plugged in).
  2 AA batteries and 1 9V battery on the right. A pair of needle-nose pliers at the front.
  A couple of jumper wires, 1 red and 1 black, draped near the breadboard.
requests:
  - text: a battery
    targets: [battery-1, battery-2, battery-3]
  - text: an AA battery
    targets: [battery-1, battery-2]
  - text: the 9 volt
    targets: [battery-3]
  - text: hand me the red wire
    targets: [wire-1]
  - text: an LED
    targets: [led-1, led-2, led-3]
  - text: the pliers
    targets: [pliers-1]
  - text: a resistor
    targets: [resistor-1, resistor-2, resistor-3, resistor-4]
objects:
  - {id: station-1, category: soldering station, position: [-0.5, 0.5, 0.06]}
  - {id: resistor-1, category: resistor, position: [-0.55, 0.3, 0.003]}
  - {id: resistor-2, category: resistor, position: [-0.5, 0.32, 0.003]}
  - {id: resistor-3, category: resistor, position: [-0.46, 0.28, 0.003]}
  - {id: resistor-4, category: resistor, position: [-0.42, 0.31, 0.003]}
  - {id: breadboard-1, category: breadboard, position: [0.0, 0.35, 0.005]}
  - {id: led-1, category: led, position: [0.12, 0.3, 0.004], color: green}
  - {id: led-2, category: led, position: [0.13, 0.33, 0.004], color: green}
  - {id: led-3, category: led, position: [0.14, 0.36, 0.004], color: green}
  - {id: battery-1, category: battery, position: [0.45, 0.35, 0.007], kind: aa}
  - {id: battery-2, category: battery, position: [0.48, 0.35, 0.007], kind: aa}
  - {id: battery-3, category: battery, position: [0.53, 0.35, 0.024], kind: 9v}
  - {id: pliers-1, category: pliers, position: [0.0, 0.08, 0.01], kind: needle-nose}
  - {id: wire-1, category: jumper wire, position: [-0.08, 0.22, 0.002], color: red}
  - {id: wire-2, category: jumper wire, position: [-0.05, 0.2, 0.002], color: black}
