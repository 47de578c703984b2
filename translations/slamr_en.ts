<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>ClosureText</name>
    <message>
        <source>%1 ATE mean %2 mm rms %3 mm max %4 mm, heading rms %5° max %6°, final pose %7 mm %8°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cycle closure %2 mm over %3 readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>backward (reversed replay)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>readings %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cycle closure error %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forward loop gap %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>backward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loop closures (forward run): %1 accepted, %2 consistent with the optimised graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, %1 of %2 correct against ground truth (within 0.10 m, 2°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tag %1 (%2) error %3 mm reads %4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NavigationText</name>
    <message>
        <source>the goal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exploring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (slowed by the laser)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, scan %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Exploring, %n frontier(s): %1 m to go</source>
        <translation>
            <numerusform>Exploring, %n frontier: %1 m to go</numerusform>
            <numerusform>Exploring, %n frontiers: %1 m to go</numerusform>
        </translation>
    </message>
    <message>
        <source>To %1: %2 m left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no path: the goal is in unknown space</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no path: the goal is inside an obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no path: the robot is inside an obstacle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no path: unreachable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no map to navigate on yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the operator took over</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tag not on the map yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>blocked for %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no free side to stand on beside the tagged object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning a path to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Backing off and turning (to %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Explored: back at the start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reached %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Export map as PNG or SVG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With tag labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With the trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px per cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic (for printing)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SessionPrompts</name>
    <message>
        <source>SLAM-R sessions (*.slamr);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session &quot;%1&quot; was not closed: the workstation stopped while it was recording.
Recover the session from %2?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the changes to the session &quot;%1&quot;?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save session as</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not localised</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot could not be found in the session&apos;s map, so nothing of this run is mapped yet.
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a new map</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SlamOption</name>
    <message>
        <source>Map resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map cell size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial map size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>side of the square map at start; it grows as the robot leaves it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hole width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tinySLAM hole width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hit quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map blend weight of a hit, out of 256</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No-return quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map blend weight of a ray without a hit, out of 256</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No-return clearing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>how far a ray without a hit clears space</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ignore hits beyond</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Short-range resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cell size for a short-range laser (0 = the map resolution)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Short-range hole width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hole width for a short-range laser (0 = the hole width)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coarse search resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cell size of a second map for the pose search (0 = off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum travel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motion before a scan is integrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rotation before a scan is integrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search step xy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>first search step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search step heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search failures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed mutations before the search stops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Halve steps after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed mutations before the search steps are halved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum halvings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>halvings before the random search stops and Gauss-Newton takes over</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refinement iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gauss-Newton steps on the interpolated map after the random search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refine first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gauss-Newton from the prediction before the random search too</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Match point spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thin hits closer than this before matching (0 = use every hit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search from last motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a second search from the last scan&apos;s motion repeated, the better fit wins (long-range lasers)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum match correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a match farther than this from the odometry prediction keeps odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum match turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a match turned more than this from the odometry prediction keeps odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum match distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a match whose mean map value is worse than this keeps odometry (unknown = 32768)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weak match ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>keep odometry along match directions weaker than this fraction of the strongest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weak match maximum range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the weak match ratio holds for sensors whose maximum range is at most this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Long-range weak match ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the same for sensors of longer range (0 = off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum match points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a scan with fewer hits than this keeps odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum odometry jump</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an odometry step longer than this between scans is ignored as broken</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>random seed of the pose search (a fixed seed repeats a run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop closure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a pose graph closes loops behind the front end (off = the plain tinySLAM filter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyframe travel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a new keyframe after this much motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyframe rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a new keyframe after this much turning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sequential edge sigma xy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumed std of a front-end edge between keyframes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sequential edge sigma heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop search every</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>search for a loop closure at every n-th keyframe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop search radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>old keyframes this close to the estimate are loop candidates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop travel gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a loop candidate was driven past at least this much path ago</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop window xy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>branch-and-bound window around the estimate, plus or minus in x and y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop window heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>branch-and-bound window around the estimate, plus or minus in heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recent loop window xy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the narrower window while closures keep coming, in x and y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recent loop window heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the narrower window while closures keep coming, in heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recent closure keyframes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>closures keep coming while one was accepted within this many keyframes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop search range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hits used by the loop search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop minimum score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop rival ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reject a closure when a different pose scores this fraction of the best</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop edge sigma xy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumed std of a loop-closure edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop edge sigma heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robust kernel width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cauchy kernel width on loop edges, in sigmas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robust sequential edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robust kernel on front-end edges too (lets closures overrule a bad match)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimisation iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Levenberg-Marquardt iterations per optimisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimise at correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimise at once when a closure disagrees with the estimate by this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimise at turn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pending closures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>otherwise optimise once this many agreeing closures have piled up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rebuild shift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rebuild the map once a keyframe moved this far since it was drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry smoothing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weight of the odometry between scans in the trajectory&apos;s positions (0 = off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Odometry smoothing width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cauchy width on a step&apos;s disagreement with odometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prune history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drop the scans of keyframes whose place earlier passes already hold (bounded memory)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prune radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>keyframes this close hold the same place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prune heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>...when they face within this angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passes kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>keep the scans of this many passes per place and heading; 0 keeps every scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass travel gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>passes are told apart by at least this much path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use tags</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RFID tags correct the robot&apos;s pose as landmarks (off: they are only placed and named)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the reader&apos;s maximum read range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Typical read distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>where a tag typically is when first read (within the read range)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Antenna x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the reader antenna in the robot frame, forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Antenna y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the reader antenna in the robot frame, to the left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Antenna heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>where the reader antenna faces in the robot frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>spread of a tag around the reader at one read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest object radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>larger blobs around a tag are walls, not tagged objects</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Front end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Matcher</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tags</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean likelihood a loop closure needs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop search lag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>apply a loop search this many keyframes later, searching beside the front end; 0 = at once</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>SLAM-R mapping workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tag table (CSV) to load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CARMEN log to replay, or a session (.slamr) to open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start the built-in simulator on a shipped world (default %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --simulate: drive script the robot follows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --simulate: simulator speed (default 1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::ClosureResultDialog</name>
    <message>
        <source>Save plot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::DeviceController</name>
    <message>
        <source>Simulator: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulator stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>live from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Starting the simulator: world %1%2 at %3× speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, drive %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulating %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop sent to the base</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: no base connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base: battery low (%1 V): charge it soon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base: left wheel stalled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base: right wheel stalled</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::DeviceDetection</name>
    <message numerus="yes">
        <source>Detect devices: probing %n port(s)</source>
        <translation>
            <numerusform>Detect devices: probing %n port</numerusform>
            <numerusform>Detect devices: probing %n ports</numerusform>
        </translation>
    </message>
    <message>
        <source>Detect devices: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the laser</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the RFID reader</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the base</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::DeviceDetectionPanel</name>
    <message>
        <source>Detect devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Probe every serial port for the laser, the base and the RFID reader, and fill in their ports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hokuyo laser</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 (serial %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: Pioneer base (already streaming, model not asked)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: Pioneer %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: ID-12 RFID reader (tag %2 in range)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: silent; may be the RFID reader, which only talks when a tag is in range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unknown device (%2 bytes, none understood)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot open (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Probing %n port(s)…</source>
        <translation>
            <numerusform>Probing %n port…</numerusform>
            <numerusform>Probing %n ports…</numerusform>
        </translation>
    </message>
    <message>
        <source>No serial port found. Is the adapter plugged in?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: in use by %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: silent, nothing answered</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>No device answered on %n port(s).</source>
        <translation>
            <numerusform>No device answered on %n port.</numerusform>
            <numerusform>No device answered on %n ports.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n device(s) found; each one&apos;s panel below has its port.</source>
        <translation>
            <numerusform>%n device found; its panel below has its port.</numerusform>
            <numerusform>%n devices found; each one&apos;s panel below has its port.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>slamr::DevicePanel</name>
    <message>
        <source>A detected serial port, or type a path such as a simulator&apos;s /dev/pts/N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look for serial ports again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>messages %1 · checksum errors %2 · dropped bytes %3 · reconnects %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time: host arrival</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot connect: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>streaming, %1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost, reconnecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost, reconnecting: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery: not reported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery low: %1 V, charge soon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery %1 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>both wheels stalled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left wheel stalled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right wheel stalled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected, idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time: device clock · arrival jitter %1 ms rms, %2 ms max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>host clock minus device clock: %1 s (the device counts from its power-up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (stale)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::EvaluateController</name>
    <message>
        <source>E&amp;valuate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cycle-closure test…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay the current run forward, then reversed, and compare where they end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test: one is already running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test: no measurement source (replay a log, open a session or simulate with a drive script first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test on %1: forward, then reversed replay…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test: forward, then reversed replay…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The test failed:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test on %1: %2 mm over %3 readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle-closure test: choose the measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CARMEN logs and sessions (*.clf *.log *.carmen *.slamr);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A test is already running.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::ExportController</name>
    <message>
        <source>E&amp;xport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map as &amp;PNG or SVG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map as P&amp;GM + YAML…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Trajectory…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tags as &amp;CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export: there is no map yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map PGM + YAML</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export: there is no trajectory yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tag table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export: another export is still being written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing %1 to %2…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export of %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not export the %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export map as PNG or SVG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export map as PGM + YAML</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PGM images (*.pgm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export tags as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tag tables (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RFID tag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map SVG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SLAM-R map, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SLAM-R trajectories (*.txt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TUM trajectories, for evo (*.tum)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::LogConsole</name>
    <message>
        <source>Log</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::MainWindow</name>
    <message>
        <source>SLAM-R Workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>settings: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready. File → Open CARMEN log… replays a log through the SLAM worker.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Laser (URG, SCIP 2.0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RFID reader (ID-12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base (P2OS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teleop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tags</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open CARMEN log…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Stop replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import tags…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export tags…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit to content</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow the &amp;robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SLAM input queue full: %1 measurement(s) dropped so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replaying %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replaying %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay of %1 stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replayed %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 measurements replayed%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (stopped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open %1 (see the log)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open CARMEN log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CARMEN logs (*.clf *.log *.carmen);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the built-in simulator (slamr sim) and connect every device to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Simulate…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Disconnect all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences saved; SLAM options apply from the next replay or session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seeking to %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mapping continues in session %1 (File → New session starts a fresh map)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulating %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulator running: world %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>could not open %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>new session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rebuilding the session %1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session rebuilt from %1 measurement(s)%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot follows the world&apos;s drive script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>World</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>World %1 ships no drive script: drive it with the teleop pad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>devices disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>saving %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>could not save %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session rebuilt: the same map and trajectory as saved (%1 poses)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rebuild of this session differs from the saved map by up to %1 mm and %2° (%3 poses compared). The saved map stays on screen; connecting the devices continues from the rebuilt estimate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>session %1: saved map shown (rebuild differs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>localising…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>localising… (the robot is being placed in %1&apos;s map)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localising the robot in session %1 before mapping goes on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not localised</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not localised: nothing of this run is mapped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>localised (score %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not localised: nothing is mapped (start the robot again, or File ▸ New session)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::MapCanvas</name>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n tag name(s) hidden at this zoom: zoom in to read them</source>
        <translation>
            <numerusform>%n tag name hidden at this zoom: zoom in to read it</numerusform>
            <numerusform>%n tag names hidden at this zoom: zoom in to read them</numerusform>
        </translation>
    </message>
    <message>
        <source>Go to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send the robot to (%1, %2) m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::NavigationController</name>
    <message>
        <source>Go to: no tag %1 in the table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigating to tag %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigating to (%1, %2) m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exploring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation needs a base: connect one or start the simulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation stopped: emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation cancelled: the operator took over</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation: goal reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::NavigationUi</name>
    <message>
        <source>&amp;Explore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive to frontier after frontier until the map has no open edge, then come back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cancel navigation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the robot and forget the goal (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;mergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zero velocity, the base&apos;s emergency stop, navigation cancelled (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Navigate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::PreferencesDialog</name>
    <message>
        <source>As fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SLAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>General</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put every SLAM option back to the value docs/algorithm.md measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Changes apply from the next replay, simulation or device session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the device panels start with; you can still change them there before connecting.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. /dev/ttyACM0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes the next time the workstation starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The speed a new replay starts at; the replay bar changes it while replaying.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed: a whole number from 0 to 18446744073709551615</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::ReplayBar</name>
    <message>
        <source>Replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed, in multiples of the log&apos;s own time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to seek: the map is rebuilt from the start of the log up to there</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go on replaying</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold the replay where it is</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::SessionController</name>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is in use by another workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot record the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discarded the unclosed recording %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot recover %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recovered %1 measurement(s) and %2 tag(s) from %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot start a new session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the session %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1: %2 measurement(s), %3 tag(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices started before the session was rebuilt: mapping goes on from the part replayed so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>session.slamr</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session saved to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start a new session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>open %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A save to %1 is under way: %2 is not saved now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saving the session to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot %1 while the session is being saved to %2: try again when the save has finished</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::SessionMenu</name>
    <message>
        <source>&amp;New session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;ave session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — SLAM-R Workstation</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::SimLauncher</name>
    <message>
        <source>cannot start %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the slamr binary was found neither beside the workstation nor in PATH</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the simulator exited (code %1) before it was ready: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the simulator crashed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::StatusBarController</name>
    <message>
        <source>idle, not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cursor —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t %1 s  x %2 m  y %3 m  θ %4°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scans %1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>queue %1/%2, dropped %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map %1×%2 cells (%3×%4 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cursor %1, %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paused at %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replaying %1 %</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::TagPanel</name>
    <message>
        <source>Add…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot import %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported tags from %1 (%n bad line(s))</source>
        <translation>
            <numerusform>Imported tags from %1 (%n bad line)</numerusform>
            <numerusform>Imported tags from %1 (%n bad lines)</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot export to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Exported %n tag(s) to %1</source>
        <translation>
            <numerusform>Exported %n tag to %1</numerusform>
            <numerusform>Exported %n tags to %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Add tag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tag ID (as the reader reports it):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tag %1 is already in the table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import tags</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tag tables (*.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export tags</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tag tables (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tag %1 was read by the reader: it stays on the map (only a name can be deleted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not on the map yet: the reader has not seen this tag</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::TagTableModel</name>
    <message>
        <source>Rename tag %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add tag %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete tag %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last seen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>moved %1 m at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: from (%2, %3) to (%4, %5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import tags from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s after the run began</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::TeleopPad</name>
    <message>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured: —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click here, then drive with the arrow keys or WASD.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured: %1 m/s, %2 rad/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed limit: %1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>commanded: %1 m/s, %2 rad/s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::TimeText</name>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::Workstation</name>
    <message>
        <source>Simulate: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 tag name(s) suggested by world %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::devices::DeviceDriver</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: opened %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no data from %1 for %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link lost on %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 (ignored)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::devices::HokuyoDriver</name>
    <message>
        <source>no valid SCIP 2.0 reply on %1 after %2 attempts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MD stream ended with status %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>laser: VV: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>laser: PP: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>laser reports: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>laser did not switch on (BM status %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>laser: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::devices::Id12Driver</name>
    <message>
        <source>rfid: bad checksum in frame for %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>slamr::devices::PioneerDriver</name>
    <message>
        <source>no SYNC echo on %1 after %2 attempts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base: connected to %1 (%2 %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot controller was reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base: CONFIG: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base: reconnected, odometry continues from the last reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base: the robot&apos;s speed limits %1 m/s, %2 deg/s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
