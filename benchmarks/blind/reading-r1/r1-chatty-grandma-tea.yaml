name: r1-chatty-grandma-tea
batch: reading-r1
style: chatty-prose
description: "We always do tea in the garden when Grandma visits. She insists, even in October, and she brings her own teapot because she says ours makes the tea taste of metal, which I've never noticed, but you don't argue with Grandma. So there's her teapot, the one with the painted roses, in the middle of the table, and three teacups around it, all white. My husband set out a plate with four shortbread biscuits on it to the left of the teapot; there were six, but the dog got one and I'm not saying who got the other. There's also a small jug of milk to the right of the teapot. Oh, and the sugar bowl never made it out of the kitchen, so don't go looking for that."
requests:
  - text: "a teacup"
    targets: ["teacup-1", "teacup-2", "teacup-3"]
  - text: "could I have a biscuit"
    targets: ["biscuit-1", "biscuit-2", "biscuit-3", "biscuit-4"]
  - text: "the milk"
    targets: ["jug-1"]
  - text: "the sugar bowl"
    targets: []
objects:
  - {id: "teapot-1", category: "teapot", position: [0.0, 0.5, 0.07], pattern: "roses"}
  - {id: "teacup-1", category: "teacup", position: [-0.13, 0.36, 0.03], color: "white"}
  - {id: "teacup-2", category: "teacup", position: [0.13, 0.36, 0.03], color: "white"}
  - {id: "teacup-3", category: "teacup", position: [0.0, 0.66, 0.03], color: "white"}
  - {id: "plate-1", category: "plate", position: [-0.32, 0.5, 0.01]}
  - {id: "biscuit-1", category: "biscuit", position: [-0.35, 0.48, 0.02], rests_on: "plate-1", kind: "shortbread"}
  - {id: "biscuit-2", category: "biscuit", position: [-0.29, 0.48, 0.02], rests_on: "plate-1", kind: "shortbread"}
  - {id: "biscuit-3", category: "biscuit", position: [-0.35, 0.53, 0.02], rests_on: "plate-1", kind: "shortbread"}
  - {id: "biscuit-4", category: "biscuit", position: [-0.29, 0.53, 0.02], rests_on: "plate-1", kind: "shortbread"}
  - {id: "jug-1", category: "jug", position: [0.28, 0.5, 0.06], contents: "milk"}
