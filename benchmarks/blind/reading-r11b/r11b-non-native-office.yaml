name: r11b-non-native-office
batch: "reading-r11b"
style: "non-native"
description: >
  My desk in office is like this. In the left side I have printer, it is not working since
  Monday. Next the printer is one packet of paper, not opened. In middle is laptop, is closed.
  Right from laptop I put my glasses case and the glasses is inside of it. Also two cups of
  tea, both are cold now, one with milk, one without. Calculator is in front, grey colour.
  The plant in back corner is not real, is plastic one.
requests:
  - text: a cup of tea
    targets: [cup-1, cup-2]
  - text: the tea without milk
    targets: [cup-2]
  - text: my glasses
    targets: [glasses-1]
  - text: the glasses case
    targets: [case-1]
  - text: pass me the calculator
    targets: [calculator-1]
  - text: a real plant
    targets: []
objects:
  - {id: printer-1, category: printer, position: [-0.6, 0.4, 0.12], state: not working}
  - {id: packet-1, category: packet, position: [-0.35, 0.4, 0.03], contents: paper, state: not opened}
  - {id: laptop-1, category: laptop, position: [0.0, 0.35, 0.01], state: closed}
  - {id: case-1, category: glasses case, position: [0.3, 0.35, 0.02]}
  - {id: glasses-1, category: glasses, position: [0.3, 0.35, 0.02], in: case-1}
  - {id: cup-1, category: cup, position: [0.45, 0.25, 0.05], contents: tea with milk, state: cold}
  - {id: cup-2, category: cup, position: [0.52, 0.3, 0.05], contents: tea without milk, state: cold}
  - {id: calculator-1, category: calculator, position: [0.0, 0.1, 0.01], color: grey}
  - {id: plant-1, category: plant, position: [0.65, 0.6, 0.15], material: plastic}
