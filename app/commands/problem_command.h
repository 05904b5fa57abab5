#pragma once
// `attache-cli problem SCENE [--goal FORMULA] [-o FILE]`: writes the manipulation-domain problem
// for a scene and a goal (objects, initial facts and fluents from the scene; module options naming
// the scene). The problem sets in scenes/ are generated with it (scenes/generate_problems.sh).
