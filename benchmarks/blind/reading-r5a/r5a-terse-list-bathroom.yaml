name: r5a-terse-list-bathroom
batch: "reading-r5a"
style: "terse-list"
description: >
  Toothbrush. Toothpaste. Bar of soap, two towels - one white, one grey.
  Razor, a comb, bottle of shampoo.
requests:
  - text: the grey towel please
    targets: [towel-2]
  - text: pass me a towel
    targets: [towel-1, towel-2]
  - text: where's the shampoo, give it here
    targets: [bottle-1]
  - text: the soap
    targets: [soap-1]
  - text: I need the comb
    targets: [comb-1]
objects:
  - {id: toothbrush-1, category: toothbrush, position: [-0.30, 0.20, 0.01]}
  - {id: toothpaste-1, category: toothpaste, position: [-0.20, 0.22, 0.015]}
  - {id: soap-1, category: soap, position: [-0.05, 0.30, 0.015]}
  - {id: towel-1, category: towel, position: [0.25, 0.40, 0.03], color: white}
  - {id: towel-2, category: towel, position: [0.45, 0.40, 0.03], color: grey}
  - {id: razor-1, category: razor, position: [0.05, 0.12, 0.01]}
  - {id: comb-1, category: comb, position: [0.20, 0.12, 0.005]}
  - {id: bottle-1, category: bottle, position: [-0.40, 0.45, 0.09], contents: shampoo}
