#pragma once
// Which of a pose's predicted-visible reflectors the tracker reads.

namespace testbed::runner {

/// All of them, or only the one facing the tracker most squarely (smallest
/// incidence angle). A static reflector reads only inside its acceptance
/// cone, so with a set of differently tilted reflectors "all visible" is
/// usually one or two.
enum class ReflectorReading { kAllVisible, kBest };

}  // namespace testbed::runner
