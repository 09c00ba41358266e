name: r10a-digits-craft
batch: "reading-r10a"
style: "digits"
description: >
  Craft table for the Saturday kids' class: 1 glue gun (unplugged), 3 glue sticks, a pair of
  scissors with orange handles, 5 pom-poms (2 red, 3 white), 2 sheets of felt, 1 green and
  1 grey, and a couple of googly eyes that keep rolling about.
requests:
  - text: a white pom-pom
    targets: [pompom-3, pompom-4, pompom-5]
  - text: the glue gun
    targets: [gluegun-1]
  - text: glue stick please
    targets: [gluestick-1, gluestick-2, gluestick-3]
  - text: the green felt
    targets: [felt-1]
  - text: one googly eye
    targets: [eye-1, eye-2]
  - text: the scissors
    targets: [scissors-1]
  - text: any pom-pom
    targets: [pompom-1, pompom-2, pompom-3, pompom-4, pompom-5]
objects:
  - id: gluegun-1
    category: glue gun
    position: [-0.45, 0.55, 0.05]
    state: unplugged
  - id: gluestick-1
    category: glue stick
    position: [-0.3, 0.3, 0.01]
  - id: gluestick-2
    category: glue stick
    position: [-0.26, 0.3, 0.01]
  - id: gluestick-3
    category: glue stick
    position: [-0.22, 0.3, 0.01]
  - id: scissors-1
    category: scissors
    position: [0.4, 0.2, 0.01]
    handle: orange
  - id: pompom-1
    category: pom-pom
    position: [0.0, 0.4, 0.015]
    color: red
  - id: pompom-2
    category: pom-pom
    position: [0.05, 0.42, 0.015]
    color: red
  - id: pompom-3
    category: pom-pom
    position: [0.1, 0.38, 0.015]
    color: white
  - id: pompom-4
    category: pom-pom
    position: [0.02, 0.48, 0.015]
    color: white
  - id: pompom-5
    category: pom-pom
    position: [0.08, 0.5, 0.015]
    color: white
  - id: felt-1
    category: felt
    position: [-0.1, 0.65, 0.001]
    color: green
  - id: felt-2
    category: felt
    position: [0.2, 0.65, 0.001]
    color: grey
  - id: eye-1
    category: googly eye
    position: [0.25, 0.3, 0.003]
  - id: eye-2
    category: googly eye
    position: [0.3, 0.35, 0.003]
