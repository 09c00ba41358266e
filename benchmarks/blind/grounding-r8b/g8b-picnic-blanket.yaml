name: g8b-picnic-blanket
batch: "grounding-r8b"
description: >
  A picnic blanket with a wicker basket holding a ham-and-cheese sandwich and a
  peanut-butter-and-jelly sandwich, a bottle of homemade lemonade, a can of
  lime La Croix sparkling water, a thermos of coffee, a tub of green grapes, a
  bag of Lay's potato chips, a bottle of Banana Boat sunscreen, a can of Off!
  bug spray, an orange frisbee, a package of wet wipes and a pocket knife.
requests:
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [can-2]
  - text: "Got anything bubbly?"
    kind: property
    targets: [can-1]
    why: Only the La Croix is said to be sparkling.
  - text: "A sandwich, but not the peanut butter one, I'm allergic."
    kind: negation
    targets: [sandwich-1]
  - text: "Chuck me the Banana Boat."
    kind: brand
    targets: [bottle-2]
    why: Banana Boat is the sunscreen brand; there is no banana.
  - text: "Something we can throw around for the dog."
    kind: use
    targets: [frisbee-1]
  - text: "A drink with no caffeine and no fizz, please."
    kind: combined
    targets: [bottle-1]
    why: Coffee has caffeine and the La Croix is fizzy; the lemonade is neither.
  - text: "Grapes or chips, I'm easy."
    kind: alternative
    targets: [tub-1, bag-1]
  - text: "Those chips, can you toss them over?"
    kind: reference
    targets: [bag-1]
objects:
  - id: basket-1
    category: basket
    material: wicker
    position: [-0.40, 0.50, 0.12]
  - id: sandwich-1
    category: sandwich
    filling: ham and cheese
    position: [-0.42, 0.50, 0.08]
    in: basket-1
  - id: sandwich-2
    category: sandwich
    filling: peanut butter and jelly
    position: [-0.38, 0.50, 0.08]
    in: basket-1
  - id: bottle-1
    category: bottle
    contents: lemonade
    position: [-0.15, 0.35, 0.12]
  - id: can-1
    category: can
    brand: la croix
    contents: sparkling water
    flavor: lime
    position: [-0.05, 0.30, 0.06]
  - id: thermos-1
    category: thermos
    contents: coffee
    position: [0.05, 0.40, 0.13]
  - id: tub-1
    category: tub
    contents: grapes
    color: green
    position: [0.15, 0.20, 0.04]
  - id: bag-1
    category: bag
    brand: lay's
    contents: potato chips
    position: [0.28, 0.22, 0.08]
  - id: bottle-2
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.40, 0.45, 0.08]
  - id: can-2
    category: can
    brand: "off!"
    contents: bug spray
    position: [0.48, 0.50, 0.09]
  - id: frisbee-1
    category: frisbee
    color: orange
    position: [0.55, 0.15, 0.01]
  - id: package-1
    category: package
    contents: wet wipes
    position: [0.00, 0.10, 0.02]
  - id: knife-1
    category: pocket knife
    position: [0.20, 0.05, 0.01]
