name: r5a-containers-vet
batch: "reading-r5a"
style: "containers"
description: >
  On the side counter in the exam room: a steel tray with three syringes in
  it, one of them already filled. A jar of cotton wool, a box of latex gloves,
  and a pill bottle of antibiotics. Then a cardboard box with a plastic tub
  inside it, and the tub holds the liver treats. The thermometer is standing
  in a paper cup.
requests:
  - text: the filled syringe
    targets: [syringe-1]
  - text: a syringe
    targets: [syringe-1, syringe-2, syringe-3]
  - text: the treats
    targets: [tub-1]
  - text: thermometer please
    targets: [thermometer-1]
  - text: the antibiotics
    targets: [bottle-1]
  - text: a box
    targets: [box-1, box-2]
  - text: cotton wool
    targets: [jar-1]
objects:
  - {id: tray-1, category: tray, position: [-0.35, 0.30, 0.01], material: steel}
  - {id: syringe-1, category: syringe, position: [-0.40, 0.30, 0.02], in: tray-1, state: filled}
  - {id: syringe-2, category: syringe, position: [-0.35, 0.30, 0.02], in: tray-1}
  - {id: syringe-3, category: syringe, position: [-0.30, 0.30, 0.02], in: tray-1}
  - {id: jar-1, category: jar, position: [-0.10, 0.40, 0.06], contents: cotton wool}
  - {id: box-1, category: box, position: [0.05, 0.40, 0.05], contents: latex gloves}
  - {id: bottle-1, category: pill bottle, position: [0.15, 0.20, 0.04], contents: antibiotics}
  - {id: box-2, category: box, position: [0.38, 0.45, 0.08], material: cardboard}
  - {id: tub-1, category: tub, position: [0.38, 0.45, 0.05], in: box-2, material: plastic, contents: liver treats}
  - {id: cup-1, category: cup, position: [0.25, 0.15, 0.05], material: paper}
  - {id: thermometer-1, category: thermometer, position: [0.25, 0.15, 0.08], in: cup-1}
