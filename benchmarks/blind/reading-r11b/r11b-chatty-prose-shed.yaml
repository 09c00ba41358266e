name: r11b-chatty-prose-shed
batch: "reading-r11b"
style: "chatty-prose"
description: >
  Right, so the potting bench in the shed, you know the one, the old thing Dad built out of
  pallets the summer before he hurt his back. It's covered in stuff from when I was repotting
  the tomatoes last weekend and I didn't get round to putting anything away because it
  started chucking it down. There's a bag of compost slumped at the back, about half used,
  and at the left end a stack of three little terracotta pots, one inside the next. My good
  trowel is there, the one with the green handle, and next to it the rusty old one I really
  should throw out one of these days. A pair of gardening gloves, muddy, naturally. The
  orange plastic watering can is there too and I think there's still a bit of water in it.
  Then there are four seed packets lying about, two of carrots and two of runner beans, and
  somewhere near the front a ball of green twine.
requests:
  - text: grab me a trowel
    targets: [trowel-1, trowel-2]
  - text: the rusty trowel, I'm finally binning it
    targets: [trowel-2]
  - text: a packet of carrot seeds
    targets: [packet-1, packet-2]
  - text: the pot at the bottom of the stack
    targets: [pot-1]
  - text: one of the terracotta pots
    targets: [pot-1, pot-2, pot-3]
  - text: pass me the watering can
    targets: [can-1]
  - text: the twine
    targets: [twine-1]
objects:
  - {id: bag-1, category: bag, position: [0.1, 0.55, 0.15], contents: compost, state: half used}
  - {id: pot-1, category: pot, position: [-0.6, 0.35, 0.05], material: terracotta, size: little}
  - {id: pot-2, category: pot, position: [-0.6, 0.35, 0.07], rests_on: pot-1, material: terracotta, size: little}
  - {id: pot-3, category: pot, position: [-0.6, 0.35, 0.09], rests_on: pot-2, material: terracotta, size: little}
  - {id: trowel-1, category: trowel, position: [-0.2, 0.25, 0.02], handle: green}
  - {id: trowel-2, category: trowel, position: [-0.12, 0.25, 0.02], state: rusty}
  - {id: gloves-1, category: gloves, position: [0.25, 0.3, 0.02], kind: gardening gloves, state: muddy}
  - {id: can-1, category: watering can, position: [0.5, 0.45, 0.15], color: orange, material: plastic, contents: water}
  - {id: packet-1, category: seed packet, position: [0.05, 0.2, 0.003], contents: carrots}
  - {id: packet-2, category: seed packet, position: [0.15, 0.15, 0.003], contents: carrots}
  - {id: packet-3, category: seed packet, position: [0.3, 0.18, 0.003], contents: runner beans}
  - {id: packet-4, category: seed packet, position: [-0.35, 0.2, 0.003], contents: runner beans}
  - {id: twine-1, category: twine, position: [0.0, 0.07, 0.04], color: green}
