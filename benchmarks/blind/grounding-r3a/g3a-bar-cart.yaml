name: "g3a-bar-cart"
batch: "grounding-r3a"
description: >
  A bar cart with a bottle of Absolut vodka, a bottle of Tanqueray gin, a
  bottle of Jack Daniel's whiskey, a bottle of Schweppes tonic water, a
  cocktail shaker, a jigger, a bottle opener, an ice bucket full of ice, an
  empty rocks glass, a jar of maraschino cherries and a small bowl with a lime
  in it.
requests:
  - text: "I'm driving tonight, anything non-alcoholic to drink?"
    kind: "property"
    targets: ["tonic-1"]
  - text: "Jack, neat. Thanks"
    kind: "brand"
    targets: ["whiskey-1"]
  - text: "a clear spirit, just not the gin"
    kind: "combined"
    targets: ["vodka-1"]
  - text: "hey can you find me something to open this beer with"
    kind: "use"
    targets: ["opener-1"]
  - text: "vodka or gin, I'm not fussy"
    kind: "alternative"
    targets: ["vodka-1", "gin-1"]
  - text: "can I get a cold beer from there?"
    kind: "category"
    targets: []
    why: "there is no beer on the cart"
objects:
  - id: "vodka-1"
    category: "bottle"
    brand: "absolut"
    contents: "vodka"
    position: [-0.35, 0.5, 0.15]
  - id: "gin-1"
    category: "bottle"
    brand: "tanqueray"
    contents: "gin"
    position: [-0.2, 0.5, 0.15]
  - id: "whiskey-1"
    category: "bottle"
    brand: "jack daniel's"
    contents: "whiskey"
    position: [-0.05, 0.5, 0.14]
  - id: "tonic-1"
    category: "bottle"
    brand: "schweppes"
    contents: "tonic water"
    position: [0.1, 0.5, 0.1]
  - id: "shaker-1"
    category: "cocktail shaker"
    position: [0.3, 0.45, 0.12]
  - id: "jigger-1"
    category: "jigger"
    position: [0.2, 0.2, 0.03]
  - id: "opener-1"
    category: "bottle opener"
    position: [0.35, 0.15, 0.01]
  - id: "ice-1"
    category: "ice bucket"
    contents: "ice"
    position: [-0.4, 0.2, 0.1]
  - id: "glass-1"
    category: "rocks glass"
    state: "empty"
    position: [-0.15, 0.2, 0.05]
  - id: "cherries-1"
    category: "jar"
    contents: "maraschino cherries"
    position: [0.05, 0.25, 0.05]
  - id: "bowl-1"
    category: "bowl"
    position: [0.45, 0.3, 0.03]
  - id: "lime-1"
    category: "lime"
    in: "bowl-1"
    position: [0.45, 0.3, 0.04]
