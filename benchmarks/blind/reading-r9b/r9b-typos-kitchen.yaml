name: r9b-typos-kitchen
batch: "reading-r9b"
style: "typos"
description: >
  kitchen countr: 3 bananas, a lofe of bread, butter dish with the lid on, big sacepan, small
  sacepan, tea towl (stripy), and the kettel at the back
requests:
  - text: the bigger saucepan
    targets: [pan-1]
  - text: a saucepan
    targets: [pan-1, pan-2]
  - text: the butter
    targets: [dish-1]
  - text: a banana
    targets: [banana-1, banana-2, banana-3]
  - text: the tea towel
    targets: [towel-1]
objects:
  - {id: banana-1, category: banana, position: [-0.4, 0.2, 0.02]}
  - {id: banana-2, category: banana, position: [-0.37, 0.22, 0.02]}
  - {id: banana-3, category: banana, position: [-0.34, 0.24, 0.02]}
  - {id: bread-1, category: loaf, position: [-0.15, 0.3, 0.05]}
  - {id: dish-1, category: butter dish, position: [0.0, 0.15, 0.02]}
  - {id: dlid-1, category: lid, rests_on: dish-1, position: [0.0, 0.15, 0.05]}
  - {id: pan-1, category: saucepan, size: 2, position: [0.2, 0.35, 0.07]}
  - {id: pan-2, category: saucepan, size: 1, position: [0.35, 0.3, 0.05]}
  - {id: towel-1, category: tea towel, pattern: stripy, position: [0.3, 0.1, 0.005]}
  - {id: kettle-1, category: kettle, position: [0.0, 0.6, 0.1]}
