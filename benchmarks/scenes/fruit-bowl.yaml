name: fruit-bowl
description: >
  A white bowl holds three apples: a red one, a green one and a yellow one. A yellow
  banana lies next to the bowl.
requests:
  - text: bring me an apple
    targets: [apple-red, apple-green, apple-yellow]
  - text: give me something to eat
    targets: [apple-red, apple-green, apple-yellow, banana-1]
  - text: bring me a pear
    targets: []
objects:
  - {id: bowl-1, category: bowl, position: [0.0, 0.4, 0.04], color: white}
  - {id: apple-red, category: apple, position: [-0.04, 0.4, 0.06], in: bowl-1, color: red}
  - {id: apple-green, category: apple, position: [0.0, 0.4, 0.06], in: bowl-1, color: green}
  - {id: apple-yellow, category: apple, position: [0.04, 0.4, 0.06], in: bowl-1, color: yellow}
  - {id: banana-1, category: banana, position: [0.18, 0.4, 0.02], color: yellow}
