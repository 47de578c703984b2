<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es" sourcelanguage="en">
<context>
    <name>ClosureText</name>
    <message>
        <source>%1 ATE mean %2 mm rms %3 mm max %4 mm, heading rms %5° max %6°, final pose %7 mm %8°</source>
        <translation>ATE %1: media %2 mm, rms %3 mm, máx. %4 mm; rumbo rms %5°, máx. %6°; pose final %7 mm %8°</translation>
    </message>
    <message>
        <source>%1: cycle closure %2 mm over %3 readings</source>
        <translation>%1: cierre del ciclo %2 mm en %3 lecturas</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>ida</translation>
    </message>
    <message>
        <source>backward (reversed replay)</source>
        <translation>vuelta (reproducción invertida)</translation>
    </message>
    <message>
        <source>readings %1</source>
        <translation>lecturas %1</translation>
    </message>
    <message>
        <source>cycle closure error %1 mm</source>
        <translation>error de cierre del ciclo %1 mm</translation>
    </message>
    <message>
        <source>forward loop gap %1 mm</source>
        <translation>hueco del bucle de ida %1 mm</translation>
    </message>
    <message>
        <source>backward</source>
        <translation>vuelta</translation>
    </message>
    <message>
        <source>odometry</source>
        <translation>odometría</translation>
    </message>
    <message>
        <source>loop closures (forward run): %1 accepted, %2 consistent with the optimised graph</source>
        <translation>cierres de bucle (recorrido de ida): %1 aceptados, %2 coherentes con el grafo optimizado</translation>
    </message>
    <message>
        <source>, %1 of %2 correct against ground truth (within 0.10 m, 2°)</source>
        <translation>, %1 de %2 correctos frente a la verdad del terreno (dentro de 0,10 m y 2°)</translation>
    </message>
    <message>
        <source>tag %1 (%2) error %3 mm reads %4</source>
        <translation>etiqueta %1 (%2): error %3 mm, lecturas %4</translation>
    </message>
</context>
<context>
    <name>NavigationText</name>
    <message>
        <source>the goal</source>
        <translation>el destino</translation>
    </message>
    <message>
        <source>the point</source>
        <translation>el punto</translation>
    </message>
    <message>
        <source>exploring</source>
        <translation>explorando</translation>
    </message>
    <message>
        <source> (slowed by the laser)</source>
        <translation> (frenado por el láser)</translation>
    </message>
    <message>
        <source>, scan %1 ms</source>
        <translation>, barrido de %1 ms</translation>
    </message>
    <message numerus="yes">
        <source>Exploring, %n frontier(s): %1 m to go</source>
        <translation>
            <numerusform>Explorando, %n frontera: faltan %1 m</numerusform>
            <numerusform>Explorando, %n fronteras: faltan %1 m</numerusform>
        </translation>
    </message>
    <message>
        <source>To %1: %2 m left</source>
        <translation>Hacia %1: faltan %2 m</translation>
    </message>
    <message>
        <source>no path: the goal is in unknown space</source>
        <translation>no hay camino: el destino está en espacio desconocido</translation>
    </message>
    <message>
        <source>no path: the goal is inside an obstacle</source>
        <translation>no hay camino: el destino está dentro de un obstáculo</translation>
    </message>
    <message>
        <source>no path: the robot is inside an obstacle</source>
        <translation>no hay camino: el robot está dentro de un obstáculo</translation>
    </message>
    <message>
        <source>no path: unreachable</source>
        <translation>no hay camino: inalcanzable</translation>
    </message>
    <message>
        <source>no map to navigate on yet</source>
        <translation>todavía no hay mapa sobre el que navegar</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelada</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>parada de emergencia</translation>
    </message>
    <message>
        <source>the operator took over</source>
        <translation>el operador tomó el control</translation>
    </message>
    <message>
        <source>tag not on the map yet: %1</source>
        <translation>la etiqueta aún no está en el mapa: %1</translation>
    </message>
    <message>
        <source>blocked for %1 s</source>
        <translation>bloqueado durante %1 s</translation>
    </message>
    <message>
        <source>no free side to stand on beside the tagged object</source>
        <translation>no hay ningún lado libre junto al objeto etiquetado donde situarse</translation>
    </message>
    <message>
        <source>Navigation: %1</source>
        <translation>Navegación: %1</translation>
    </message>
    <message>
        <source>Planning a path to %1…</source>
        <translation>Planificando un camino hacia %1…</translation>
    </message>
    <message>
        <source>Backing off and turning (to %1)</source>
        <translation>Retrocediendo y girando (hacia %1)</translation>
    </message>
    <message>
        <source>Explored: back at the start</source>
        <translation>Explorado: de vuelta en el inicio</translation>
    </message>
    <message>
        <source>Reached %1</source>
        <translation>Llegó a %1</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Falló: %1</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Export map as PNG or SVG</source>
        <translation>Exportar mapa como PNG o SVG</translation>
    </message>
    <message>
        <source>With tag labels</source>
        <translation>Con los nombres de las etiquetas</translation>
    </message>
    <message>
        <source>With the trajectory</source>
        <translation>Con la trayectoria</translation>
    </message>
    <message>
        <source> px per cell</source>
        <translation> px por celda</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Escala</translation>
    </message>
    <message>
        <source>Automatic (for printing)</source>
        <translation>Automática (para imprimir)</translation>
    </message>
</context>
<context>
    <name>SessionPrompts</name>
    <message>
        <source>SLAM-R sessions (*.slamr);;All files (*)</source>
        <translation>Sesiones SLAM-R (*.slamr);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Recover session</source>
        <translation>Recuperar sesión</translation>
    </message>
    <message>
        <source>The session &quot;%1&quot; was not closed: the workstation stopped while it was recording.
Recover the session from %2?</source>
        <translation>La sesión &quot;%1&quot; no se cerró: la estación se detuvo mientras grababa.
¿Recuperar la sesión desde %2?</translation>
    </message>
    <message>
        <source>Unsaved session</source>
        <translation>Sesión sin guardar</translation>
    </message>
    <message>
        <source>Save the changes to the session &quot;%1&quot;?</source>
        <translation>¿Guardar los cambios de la sesión &quot;%1&quot;?</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Abrir sesión</translation>
    </message>
    <message>
        <source>Save session as</source>
        <translation>Guardar sesión como</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sesión</translation>
    </message>
    <message>
        <source>Not localised</source>
        <translation>Sin localizar</translation>
    </message>
    <message>
        <source>The robot could not be found in the session&apos;s map, so nothing of this run is mapped yet.
%1</source>
        <translation>No se ha encontrado el robot en el mapa de la sesión, así que aún no se ha mapeado nada de este recorrido.
%1</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Reintentar</translation>
    </message>
    <message>
        <source>Start a new map</source>
        <translation>Empezar un mapa nuevo</translation>
    </message>
</context>
<context>
    <name>SlamOption</name>
    <message>
        <source>Map resolution</source>
        <translation>Resolución del mapa</translation>
    </message>
    <message>
        <source>map cell size</source>
        <translation>tamaño de celda del mapa</translation>
    </message>
    <message>
        <source>Initial map size</source>
        <translation>Tamaño inicial del mapa</translation>
    </message>
    <message>
        <source>side of the square map at start; it grows as the robot leaves it</source>
        <translation>lado del mapa cuadrado al empezar; crece cuando el robot sale de él</translation>
    </message>
    <message>
        <source>Hole width</source>
        <translation>Anchura del hueco</translation>
    </message>
    <message>
        <source>tinySLAM hole width</source>
        <translation>anchura del hueco de tinySLAM</translation>
    </message>
    <message>
        <source>Hit quality</source>
        <translation>Calidad de un impacto</translation>
    </message>
    <message>
        <source>map blend weight of a hit, out of 256</source>
        <translation>peso de mezcla en el mapa de un impacto, sobre 256</translation>
    </message>
    <message>
        <source>No-return quality</source>
        <translation>Calidad sin retorno</translation>
    </message>
    <message>
        <source>map blend weight of a ray without a hit, out of 256</source>
        <translation>peso de mezcla en el mapa de un rayo sin impacto, sobre 256</translation>
    </message>
    <message>
        <source>No-return clearing</source>
        <translation>Despeje sin retorno</translation>
    </message>
    <message>
        <source>how far a ray without a hit clears space</source>
        <translation>hasta dónde despeja el espacio un rayo sin impacto</translation>
    </message>
    <message>
        <source>Maximum range</source>
        <translation>Alcance máximo</translation>
    </message>
    <message>
        <source>ignore hits beyond</source>
        <translation>ignorar los impactos más allá</translation>
    </message>
    <message>
        <source>Short-range resolution</source>
        <translation>Resolución de corto alcance</translation>
    </message>
    <message>
        <source>cell size for a short-range laser (0 = the map resolution)</source>
        <translation>tamaño de celda para un láser de corto alcance (0 = la resolución del mapa)</translation>
    </message>
    <message>
        <source>Short-range hole width</source>
        <translation>Anchura del hueco de corto alcance</translation>
    </message>
    <message>
        <source>hole width for a short-range laser (0 = the hole width)</source>
        <translation>anchura del hueco para un láser de corto alcance (0 = la anchura del hueco)</translation>
    </message>
    <message>
        <source>Coarse search resolution</source>
        <translation>Resolución de la búsqueda gruesa</translation>
    </message>
    <message>
        <source>cell size of a second map for the pose search (0 = off)</source>
        <translation>tamaño de celda de un segundo mapa para la búsqueda de pose (0 = desactivado)</translation>
    </message>
    <message>
        <source>Minimum travel</source>
        <translation>Desplazamiento mínimo</translation>
    </message>
    <message>
        <source>motion before a scan is integrated</source>
        <translation>movimiento antes de integrar un barrido</translation>
    </message>
    <message>
        <source>Minimum rotation</source>
        <translation>Giro mínimo</translation>
    </message>
    <message>
        <source>rotation before a scan is integrated</source>
        <translation>giro antes de integrar un barrido</translation>
    </message>
    <message>
        <source>Search step xy</source>
        <translation>Paso de búsqueda xy</translation>
    </message>
    <message>
        <source>first search step</source>
        <translation>primer paso de la búsqueda</translation>
    </message>
    <message>
        <source>Search step heading</source>
        <translation>Paso de búsqueda de orientación</translation>
    </message>
    <message>
        <source>Search failures</source>
        <translation>Fallos de la búsqueda</translation>
    </message>
    <message>
        <source>failed mutations before the search stops</source>
        <translation>mutaciones fallidas antes de que la búsqueda se detenga</translation>
    </message>
    <message>
        <source>Halve steps after</source>
        <translation>Reducir los pasos a la mitad tras</translation>
    </message>
    <message>
        <source>failed mutations before the search steps are halved</source>
        <translation>mutaciones fallidas antes de reducir los pasos de búsqueda a la mitad</translation>
    </message>
    <message>
        <source>Maximum halvings</source>
        <translation>Reducciones a la mitad máximas</translation>
    </message>
    <message>
        <source>halvings before the random search stops and Gauss-Newton takes over</source>
        <translation>reducciones a la mitad antes de que la búsqueda aleatoria se detenga y siga Gauss-Newton</translation>
    </message>
    <message>
        <source>Refinement iterations</source>
        <translation>Iteraciones de refinamiento</translation>
    </message>
    <message>
        <source>Gauss-Newton steps on the interpolated map after the random search</source>
        <translation>pasos de Gauss-Newton sobre el mapa interpolado tras la búsqueda aleatoria</translation>
    </message>
    <message>
        <source>Refine first</source>
        <translation>Refinar primero</translation>
    </message>
    <message>
        <source>Gauss-Newton from the prediction before the random search too</source>
        <translation>Gauss-Newton desde la predicción también antes de la búsqueda aleatoria</translation>
    </message>
    <message>
        <source>Match point spacing</source>
        <translation>Separación de los puntos de ajuste</translation>
    </message>
    <message>
        <source>thin hits closer than this before matching (0 = use every hit)</source>
        <translation>aclarar los impactos más cercanos que esto antes del ajuste (0 = usar todos)</translation>
    </message>
    <message>
        <source>Search from last motion</source>
        <translation>Buscar desde el último movimiento</translation>
    </message>
    <message>
        <source>a second search from the last scan&apos;s motion repeated, the better fit wins (long-range lasers)</source>
        <translation>una segunda búsqueda repitiendo el movimiento del último barrido; gana el mejor ajuste (láseres de largo alcance)</translation>
    </message>
    <message>
        <source>Maximum match correction</source>
        <translation>Corrección máxima del ajuste</translation>
    </message>
    <message>
        <source>a match farther than this from the odometry prediction keeps odometry</source>
        <translation>un ajuste más lejos que esto de la predicción de la odometría conserva la odometría</translation>
    </message>
    <message>
        <source>Maximum match turn</source>
        <translation>Giro máximo del ajuste</translation>
    </message>
    <message>
        <source>a match turned more than this from the odometry prediction keeps odometry</source>
        <translation>un ajuste girado más que esto respecto a la predicción de la odometría conserva la odometría</translation>
    </message>
    <message>
        <source>Maximum match distance</source>
        <translation>Distancia máxima del ajuste</translation>
    </message>
    <message>
        <source>a match whose mean map value is worse than this keeps odometry (unknown = 32768)</source>
        <translation>un ajuste cuyo valor medio en el mapa es peor que esto conserva la odometría (desconocido = 32768)</translation>
    </message>
    <message>
        <source>Weak match ratio</source>
        <translation>Proporción de ajuste débil</translation>
    </message>
    <message>
        <source>keep odometry along match directions weaker than this fraction of the strongest</source>
        <translation>conservar la odometría en las direcciones del ajuste más débiles que esta fracción de la más fuerte</translation>
    </message>
    <message>
        <source>Weak match maximum range</source>
        <translation>Alcance máximo para el ajuste débil</translation>
    </message>
    <message>
        <source>the weak match ratio holds for sensors whose maximum range is at most this</source>
        <translation>la proporción de ajuste débil vale para sensores cuyo alcance máximo no supera esto</translation>
    </message>
    <message>
        <source>Long-range weak match ratio</source>
        <translation>Proporción de ajuste débil de largo alcance</translation>
    </message>
    <message>
        <source>the same for sensors of longer range (0 = off)</source>
        <translation>lo mismo para sensores de mayor alcance (0 = desactivado)</translation>
    </message>
    <message>
        <source>Minimum match points</source>
        <translation>Puntos mínimos del ajuste</translation>
    </message>
    <message>
        <source>a scan with fewer hits than this keeps odometry</source>
        <translation>un barrido con menos impactos que esto conserva la odometría</translation>
    </message>
    <message>
        <source>Maximum odometry jump</source>
        <translation>Salto máximo de odometría</translation>
    </message>
    <message>
        <source>an odometry step longer than this between scans is ignored as broken</source>
        <translation>un paso de odometría entre barridos más largo que esto se ignora por erróneo</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semilla</translation>
    </message>
    <message>
        <source>random seed of the pose search (a fixed seed repeats a run)</source>
        <translation>semilla aleatoria de la búsqueda de pose (una semilla fija repite la ejecución)</translation>
    </message>
    <message>
        <source>Loop closure</source>
        <translation>Cierre de bucles</translation>
    </message>
    <message>
        <source>a pose graph closes loops behind the front end (off = the plain tinySLAM filter)</source>
        <translation>un grafo de poses cierra bucles tras el front end (desactivado = el filtro tinySLAM simple)</translation>
    </message>
    <message>
        <source>Keyframe travel</source>
        <translation>Desplazamiento entre fotogramas clave</translation>
    </message>
    <message>
        <source>a new keyframe after this much motion</source>
        <translation>un nuevo fotograma clave tras este movimiento</translation>
    </message>
    <message>
        <source>Keyframe rotation</source>
        <translation>Giro entre fotogramas clave</translation>
    </message>
    <message>
        <source>a new keyframe after this much turning</source>
        <translation>un nuevo fotograma clave tras este giro</translation>
    </message>
    <message>
        <source>Sequential edge sigma xy</source>
        <translation>Sigma xy de la arista secuencial</translation>
    </message>
    <message>
        <source>assumed std of a front-end edge between keyframes</source>
        <translation>desviación típica supuesta de una arista del front end entre fotogramas clave</translation>
    </message>
    <message>
        <source>Sequential edge sigma heading</source>
        <translation>Sigma de orientación de la arista secuencial</translation>
    </message>
    <message>
        <source>Loop search every</source>
        <translation>Buscar bucles cada</translation>
    </message>
    <message>
        <source>search for a loop closure at every n-th keyframe</source>
        <translation>buscar un cierre de bucle cada n fotogramas clave</translation>
    </message>
    <message>
        <source>Loop search radius</source>
        <translation>Radio de búsqueda de bucles</translation>
    </message>
    <message>
        <source>old keyframes this close to the estimate are loop candidates</source>
        <translation>los fotogramas clave antiguos así de cerca de la estimación son candidatos de bucle</translation>
    </message>
    <message>
        <source>Loop travel gap</source>
        <translation>Recorrido mínimo del bucle</translation>
    </message>
    <message>
        <source>a loop candidate was driven past at least this much path ago</source>
        <translation>un candidato de bucle se pasó hace al menos este recorrido</translation>
    </message>
    <message>
        <source>Loop window xy</source>
        <translation>Ventana de bucle xy</translation>
    </message>
    <message>
        <source>branch-and-bound window around the estimate, plus or minus in x and y</source>
        <translation>ventana de ramificación y poda alrededor de la estimación, más o menos en x e y</translation>
    </message>
    <message>
        <source>Loop window heading</source>
        <translation>Ventana de bucle de orientación</translation>
    </message>
    <message>
        <source>branch-and-bound window around the estimate, plus or minus in heading</source>
        <translation>ventana de ramificación y poda alrededor de la estimación, más o menos en orientación</translation>
    </message>
    <message>
        <source>Recent loop window xy</source>
        <translation>Ventana de bucle reciente xy</translation>
    </message>
    <message>
        <source>the narrower window while closures keep coming, in x and y</source>
        <translation>la ventana más estrecha mientras siguen llegando cierres, en x e y</translation>
    </message>
    <message>
        <source>Recent loop window heading</source>
        <translation>Ventana de bucle reciente de orientación</translation>
    </message>
    <message>
        <source>the narrower window while closures keep coming, in heading</source>
        <translation>la ventana más estrecha mientras siguen llegando cierres, en orientación</translation>
    </message>
    <message>
        <source>Recent closure keyframes</source>
        <translation>Fotogramas clave de cierre reciente</translation>
    </message>
    <message>
        <source>closures keep coming while one was accepted within this many keyframes</source>
        <translation>siguen llegando cierres mientras se aceptó uno en estos fotogramas clave</translation>
    </message>
    <message>
        <source>Loop search range</source>
        <translation>Alcance de la búsqueda de bucles</translation>
    </message>
    <message>
        <source>hits used by the loop search</source>
        <translation>impactos que usa la búsqueda de bucles</translation>
    </message>
    <message>
        <source>Loop minimum score</source>
        <translation>Puntuación mínima del bucle</translation>
    </message>
    <message>
        <source>Loop rival ratio</source>
        <translation>Proporción del rival del bucle</translation>
    </message>
    <message>
        <source>reject a closure when a different pose scores this fraction of the best</source>
        <translation>rechazar un cierre cuando otra pose puntúa esta fracción de la mejor</translation>
    </message>
    <message>
        <source>Loop edge sigma xy</source>
        <translation>Sigma xy de la arista de bucle</translation>
    </message>
    <message>
        <source>assumed std of a loop-closure edge</source>
        <translation>desviación típica supuesta de una arista de cierre de bucle</translation>
    </message>
    <message>
        <source>Loop edge sigma heading</source>
        <translation>Sigma de orientación de la arista de bucle</translation>
    </message>
    <message>
        <source>Robust kernel width</source>
        <translation>Anchura del núcleo robusto</translation>
    </message>
    <message>
        <source>Cauchy kernel width on loop edges, in sigmas</source>
        <translation>anchura del núcleo de Cauchy en las aristas de bucle, en sigmas</translation>
    </message>
    <message>
        <source>Robust sequential edges</source>
        <translation>Aristas secuenciales robustas</translation>
    </message>
    <message>
        <source>the robust kernel on front-end edges too (lets closures overrule a bad match)</source>
        <translation>el núcleo robusto también en las aristas del front end (los cierres pueden corregir un mal ajuste)</translation>
    </message>
    <message>
        <source>Optimisation iterations</source>
        <translation>Iteraciones de optimización</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt iterations per optimisation</source>
        <translation>iteraciones de Levenberg-Marquardt por optimización</translation>
    </message>
    <message>
        <source>Optimise at correction</source>
        <translation>Optimizar a partir de una corrección de</translation>
    </message>
    <message>
        <source>optimise at once when a closure disagrees with the estimate by this</source>
        <translation>optimizar en seguida cuando un cierre discrepa de la estimación en esto</translation>
    </message>
    <message>
        <source>Optimise at turn</source>
        <translation>Optimizar a partir de un giro de</translation>
    </message>
    <message>
        <source>Pending closures</source>
        <translation>Cierres pendientes</translation>
    </message>
    <message>
        <source>otherwise optimise once this many agreeing closures have piled up</source>
        <translation>si no, optimizar cuando se acumulen estos cierres concordantes</translation>
    </message>
    <message>
        <source>Rebuild shift</source>
        <translation>Desplazamiento para reconstruir</translation>
    </message>
    <message>
        <source>rebuild the map once a keyframe moved this far since it was drawn</source>
        <translation>reconstruir el mapa cuando un fotograma clave se movió esto desde que se dibujó</translation>
    </message>
    <message>
        <source>Odometry smoothing</source>
        <translation>Suavizado con odometría</translation>
    </message>
    <message>
        <source>weight of the odometry between scans in the trajectory&apos;s positions (0 = off)</source>
        <translation>peso de la odometría entre barridos en las posiciones de la trayectoria (0 = desactivado)</translation>
    </message>
    <message>
        <source>Odometry smoothing width</source>
        <translation>Anchura del suavizado con odometría</translation>
    </message>
    <message>
        <source>Cauchy width on a step&apos;s disagreement with odometry</source>
        <translation>anchura de Cauchy de la discrepancia de un paso con la odometría</translation>
    </message>
    <message>
        <source>Prune history</source>
        <translation>Podar el historial</translation>
    </message>
    <message>
        <source>drop the scans of keyframes whose place earlier passes already hold (bounded memory)</source>
        <translation>descartar los barridos de fotogramas clave cuyo lugar ya guardan pasadas anteriores (memoria acotada)</translation>
    </message>
    <message>
        <source>Prune radius</source>
        <translation>Radio de poda</translation>
    </message>
    <message>
        <source>keyframes this close hold the same place</source>
        <translation>los fotogramas clave así de cerca guardan el mismo lugar</translation>
    </message>
    <message>
        <source>Prune heading</source>
        <translation>Orientación de poda</translation>
    </message>
    <message>
        <source>...when they face within this angle</source>
        <translation>...si miran dentro de este ángulo</translation>
    </message>
    <message>
        <source>Passes kept</source>
        <translation>Pasadas conservadas</translation>
    </message>
    <message>
        <source>keep the scans of this many passes per place and heading; 0 keeps every scan</source>
        <translation>conservar los barridos de estas pasadas por lugar y orientación; 0 conserva todos</translation>
    </message>
    <message>
        <source>Pass travel gap</source>
        <translation>Recorrido entre pasadas</translation>
    </message>
    <message>
        <source>passes are told apart by at least this much path</source>
        <translation>las pasadas se distinguen por al menos este recorrido</translation>
    </message>
    <message>
        <source>Use tags</source>
        <translation>Usar etiquetas</translation>
    </message>
    <message>
        <source>RFID tags correct the robot&apos;s pose as landmarks (off: they are only placed and named)</source>
        <translation>las etiquetas RFID corrigen la pose del robot como puntos de referencia (desactivado: solo se sitúan y se nombran)</translation>
    </message>
    <message>
        <source>Read range</source>
        <translation>Alcance de lectura</translation>
    </message>
    <message>
        <source>the reader&apos;s maximum read range</source>
        <translation>el alcance máximo de lectura del lector</translation>
    </message>
    <message>
        <source>Typical read distance</source>
        <translation>Distancia de lectura típica</translation>
    </message>
    <message>
        <source>where a tag typically is when first read (within the read range)</source>
        <translation>dónde suele estar una etiqueta en su primera lectura (dentro del alcance)</translation>
    </message>
    <message>
        <source>Antenna x</source>
        <translation>Antena x</translation>
    </message>
    <message>
        <source>the reader antenna in the robot frame, forward</source>
        <translation>la antena del lector en el sistema del robot, hacia delante</translation>
    </message>
    <message>
        <source>Antenna y</source>
        <translation>Antena y</translation>
    </message>
    <message>
        <source>the reader antenna in the robot frame, to the left</source>
        <translation>la antena del lector en el sistema del robot, hacia la izquierda</translation>
    </message>
    <message>
        <source>Antenna heading</source>
        <translation>Orientación de la antena</translation>
    </message>
    <message>
        <source>where the reader antenna faces in the robot frame</source>
        <translation>hacia dónde mira la antena del lector en el sistema del robot</translation>
    </message>
    <message>
        <source>Read spread</source>
        <translation>Dispersión de lectura</translation>
    </message>
    <message>
        <source>spread of a tag around the reader at one read</source>
        <translation>dispersión de una etiqueta alrededor del lector en una lectura</translation>
    </message>
    <message>
        <source>Largest object radius</source>
        <translation>Radio máximo de un objeto</translation>
    </message>
    <message>
        <source>larger blobs around a tag are walls, not tagged objects</source>
        <translation>las manchas mayores alrededor de una etiqueta son paredes, no objetos etiquetados</translation>
    </message>
    <message>
        <source>Front end</source>
        <translation>Front end</translation>
    </message>
    <message>
        <source>Matcher</source>
        <translation>Ajuste de barridos</translation>
    </message>
    <message>
        <source>Back end</source>
        <translation>Back end</translation>
    </message>
    <message>
        <source>Tags</source>
        <translation>Etiquetas</translation>
    </message>
    <message>
        <source>mean likelihood a loop closure needs</source>
        <translation>verosimilitud media que necesita un cierre de bucle</translation>
    </message>
    <message>
        <source>Loop search lag</source>
        <translation>Retardo de la búsqueda de bucles</translation>
    </message>
    <message>
        <source>apply a loop search this many keyframes later, searching beside the front end; 0 = at once</source>
        <translation>aplica una búsqueda de bucles tantos fotogramas clave después, buscando junto al front end; 0 = en el acto</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>SLAM-R mapping workstation</source>
        <translation>Estación de mapeo SLAM-R</translation>
    </message>
    <message>
        <source>Tag table (CSV) to load</source>
        <translation>Tabla de etiquetas (CSV) a cargar</translation>
    </message>
    <message>
        <source>CARMEN log to replay, or a session (.slamr) to open</source>
        <translation>Registro CARMEN a reproducir, o sesión (.slamr) a abrir</translation>
    </message>
    <message>
        <source>Start the built-in simulator on a shipped world (default %1)</source>
        <translation>Iniciar el simulador integrado en uno de los mundos incluidos (predeterminado: %1)</translation>
    </message>
    <message>
        <source>With --simulate: drive script the robot follows</source>
        <translation>Con --simulate: guion de conducción que sigue el robot</translation>
    </message>
    <message>
        <source>With --simulate: simulator speed (default 1)</source>
        <translation>Con --simulate: velocidad del simulador (predeterminada: 1)</translation>
    </message>
</context>
<context>
    <name>slamr::ClosureResultDialog</name>
    <message>
        <source>Save plot…</source>
        <translation>Guardar gráfica…</translation>
    </message>
    <message>
        <source>Cycle-closure test: %1</source>
        <translation>Prueba de cierre de ciclo: %1</translation>
    </message>
    <message>
        <source>Save plot</source>
        <translation>Guardar gráfica</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Imágenes PNG (*.png)</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>No se pudo escribir %1: %2</translation>
    </message>
</context>
<context>
    <name>slamr::DeviceController</name>
    <message>
        <source>Simulator: %1</source>
        <translation>Simulador: %1</translation>
    </message>
    <message>
        <source>Simulator stopped</source>
        <translation>Simulador detenido</translation>
    </message>
    <message>
        <source>live from %1</source>
        <translation>en directo desde %1</translation>
    </message>
    <message>
        <source>Connecting to %1</source>
        <translation>Conectando a %1</translation>
    </message>
    <message>
        <source>Starting the simulator: world %1%2 at %3× speed</source>
        <translation>Iniciando el simulador: mundo %1%2 a velocidad %3×</translation>
    </message>
    <message>
        <source>, drive %1</source>
        <translation>, guion de conducción %1</translation>
    </message>
    <message>
        <source>simulating %1</source>
        <translation>simulando %1</translation>
    </message>
    <message>
        <source>Emergency stop sent to the base</source>
        <translation>Parada de emergencia enviada a la base</translation>
    </message>
    <message>
        <source>Emergency stop: no base connected</source>
        <translation>Parada de emergencia: no hay ninguna base conectada</translation>
    </message>
    <message>
        <source>base: battery low (%1 V): charge it soon</source>
        <translation>base: batería baja (%1 V): cárguela pronto</translation>
    </message>
    <message>
        <source>base: left wheel stalled</source>
        <translation>base: rueda izquierda bloqueada</translation>
    </message>
    <message>
        <source>base: right wheel stalled</source>
        <translation>base: rueda derecha bloqueada</translation>
    </message>
</context>
<context>
    <name>slamr::DeviceDetection</name>
    <message numerus="yes">
        <source>Detect devices: probing %n port(s)</source>
        <translation>
            <numerusform>Detectar dispositivos: sondeando %n puerto</numerusform>
            <numerusform>Detectar dispositivos: sondeando %n puertos</numerusform>
        </translation>
    </message>
    <message>
        <source>Detect devices: %1</source>
        <translation>Detectar dispositivos: %1</translation>
    </message>
    <message>
        <source>the laser</source>
        <translation>el láser</translation>
    </message>
    <message>
        <source>the RFID reader</source>
        <translation>el lector RFID</translation>
    </message>
    <message>
        <source>the base</source>
        <translation>la base</translation>
    </message>
</context>
<context>
    <name>slamr::DeviceDetectionPanel</name>
    <message>
        <source>Detect devices</source>
        <translation>Detectar dispositivos</translation>
    </message>
    <message>
        <source>Probe every serial port for the laser, the base and the RFID reader, and fill in their ports</source>
        <translation>Sondear cada puerto serie en busca del láser, la base y el lector RFID, y rellenar sus puertos</translation>
    </message>
    <message>
        <source>Hokuyo laser</source>
        <translation>láser Hokuyo</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: %2 (serial %3)</source>
        <translation>%1: %2 (n.º de serie %3)</translation>
    </message>
    <message>
        <source>%1: Pioneer base (already streaming, model not asked)</source>
        <translation>%1: base Pioneer (ya emitía datos, modelo no consultado)</translation>
    </message>
    <message>
        <source>%1: Pioneer %2</source>
        <translation>%1: Pioneer %2</translation>
    </message>
    <message>
        <source>%1: ID-12 RFID reader (tag %2 in range)</source>
        <translation>%1: lector RFID ID-12 (etiqueta %2 al alcance)</translation>
    </message>
    <message>
        <source>%1: silent; may be the RFID reader, which only talks when a tag is in range</source>
        <translation>%1: en silencio; puede ser el lector RFID, que solo habla cuando hay una etiqueta al alcance</translation>
    </message>
    <message>
        <source>%1: unknown device (%2 bytes, none understood)</source>
        <translation>%1: dispositivo desconocido (%2 bytes, ninguno comprensible)</translation>
    </message>
    <message>
        <source>%1: cannot open (%2)</source>
        <translation>%1: no se puede abrir (%2)</translation>
    </message>
    <message numerus="yes">
        <source>Probing %n port(s)…</source>
        <translation>
            <numerusform>Sondeando %n puerto…</numerusform>
            <numerusform>Sondeando %n puertos…</numerusform>
        </translation>
    </message>
    <message>
        <source>No serial port found. Is the adapter plugged in?</source>
        <translation>No se encontró ningún puerto serie. ¿Está conectado el adaptador?</translation>
    </message>
    <message>
        <source>%1: in use by %2</source>
        <translation>%1: en uso por %2</translation>
    </message>
    <message>
        <source>%1: silent, nothing answered</source>
        <translation>%1: en silencio, nada respondió</translation>
    </message>
    <message numerus="yes">
        <source>No device answered on %n port(s).</source>
        <translation>
            <numerusform>Ningún dispositivo respondió en %n puerto.</numerusform>
            <numerusform>Ningún dispositivo respondió en %n puertos.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n device(s) found; each one&apos;s panel below has its port.</source>
        <translation>
            <numerusform>%n dispositivo encontrado; su panel, abajo, tiene su puerto.</numerusform>
            <numerusform>%n dispositivos encontrados; el panel de cada uno, abajo, tiene su puerto.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>slamr::DevicePanel</name>
    <message>
        <source>A detected serial port, or type a path such as a simulator&apos;s /dev/pts/N</source>
        <translation>Un puerto serie detectado, o escriba una ruta como el /dev/pts/N de un simulador</translation>
    </message>
    <message>
        <source>Look for serial ports again</source>
        <translation>Buscar puertos serie de nuevo</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Puerto</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baudios</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>conectando…</translation>
    </message>
    <message>
        <source>messages %1 · checksum errors %2 · dropped bytes %3 · reconnects %4</source>
        <translation>mensajes %1 · errores de suma %2 · bytes descartados %3 · reconexiones %4</translation>
    </message>
    <message>
        <source>time: host arrival</source>
        <translation>hora: llegada al ordenador</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>no conectado</translation>
    </message>
    <message>
        <source>cannot connect</source>
        <translation>no se puede conectar</translation>
    </message>
    <message>
        <source>cannot connect: %1</source>
        <translation>no se puede conectar: %1</translation>
    </message>
    <message>
        <source>streaming, %1 Hz</source>
        <translation>recibiendo datos, %1 Hz</translation>
    </message>
    <message>
        <source>lost, reconnecting…</source>
        <translation>perdido, reconectando…</translation>
    </message>
    <message>
        <source>lost, reconnecting: %1</source>
        <translation>perdido, reconectando: %1</translation>
    </message>
    <message>
        <source>battery: not reported</source>
        <translation>batería: sin lectura</translation>
    </message>
    <message>
        <source>battery low: %1 V, charge soon</source>
        <translation>batería baja: %1 V, cárguela pronto</translation>
    </message>
    <message>
        <source>battery %1 V</source>
        <translation>batería %1 V</translation>
    </message>
    <message>
        <source>both wheels stalled</source>
        <translation>ambas ruedas bloqueadas</translation>
    </message>
    <message>
        <source>left wheel stalled</source>
        <translation>rueda izquierda bloqueada</translation>
    </message>
    <message>
        <source>right wheel stalled</source>
        <translation>rueda derecha bloqueada</translation>
    </message>
    <message>
        <source>connected, idle</source>
        <translation>conectado, en reposo</translation>
    </message>
    <message>
        <source>time: device clock · arrival jitter %1 ms rms, %2 ms max</source>
        <translation>hora: reloj del dispositivo · variación de llegada %1 ms rms, %2 ms máx.</translation>
    </message>
    <message>
        <source>host clock minus device clock: %1 s (the device counts from its power-up)</source>
        <translation>reloj del equipo menos reloj del dispositivo: %1 s (el dispositivo cuenta desde su encendido)</translation>
    </message>
    <message>
        <source>%1 (stale)</source>
        <translation>%1 (desactualizado)</translation>
    </message>
</context>
<context>
    <name>slamr::EvaluateController</name>
    <message>
        <source>E&amp;valuate</source>
        <translation>Eval&amp;uar</translation>
    </message>
    <message>
        <source>&amp;Cycle-closure test…</source>
        <translation>&amp;Prueba de cierre de ciclo…</translation>
    </message>
    <message>
        <source>Replay the current run forward, then reversed, and compare where they end</source>
        <translation>Reproducir el recorrido actual hacia delante y luego en sentido inverso, y comparar dónde termina cada uno</translation>
    </message>
    <message>
        <source>Cycle-closure test: one is already running</source>
        <translation>Prueba de cierre de ciclo: ya hay una en curso</translation>
    </message>
    <message>
        <source>Cycle-closure test: no measurement source (replay a log, open a session or simulate with a drive script first)</source>
        <translation>Prueba de cierre de ciclo: no hay fuente de medidas (primero reproduzca un registro, abra una sesión o simule con un guion de conducción)</translation>
    </message>
    <message>
        <source>Cycle-closure test on %1: forward, then reversed replay…</source>
        <translation>Prueba de cierre de ciclo sobre %1: reproducción hacia delante y luego inversa…</translation>
    </message>
    <message>
        <source>Cycle-closure test: forward, then reversed replay…</source>
        <translation>Prueba de cierre de ciclo: reproducción hacia delante y luego inversa…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>Evaluar</translation>
    </message>
    <message>
        <source>Cycle-closure test: %1</source>
        <translation>Prueba de cierre de ciclo: %1</translation>
    </message>
    <message>
        <source>Cycle-closure test</source>
        <translation>Prueba de cierre de ciclo</translation>
    </message>
    <message>
        <source>The test failed:
%1</source>
        <translation>La prueba falló:
%1</translation>
    </message>
    <message>
        <source>Cycle-closure test on %1: %2 mm over %3 readings</source>
        <translation>Prueba de cierre de ciclo sobre %1: %2 mm en %3 lecturas</translation>
    </message>
    <message>
        <source>Cycle-closure test: choose the measurements</source>
        <translation>Prueba de cierre de ciclo: elija las medidas</translation>
    </message>
    <message>
        <source>CARMEN logs and sessions (*.clf *.log *.carmen *.slamr);;All files (*)</source>
        <translation>Registros CARMEN y sesiones (*.clf *.log *.carmen *.slamr);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>A test is already running.</source>
        <translation>Ya hay una prueba en curso.</translation>
    </message>
</context>
<context>
    <name>slamr::ExportController</name>
    <message>
        <source>E&amp;xport</source>
        <translation>E&amp;xportar</translation>
    </message>
    <message>
        <source>Map as &amp;PNG or SVG…</source>
        <translation>Mapa como &amp;PNG o SVG…</translation>
    </message>
    <message>
        <source>Map as P&amp;GM + YAML…</source>
        <translation>Mapa como P&amp;GM + YAML…</translation>
    </message>
    <message>
        <source>&amp;Trajectory…</source>
        <translation>&amp;Trayectoria…</translation>
    </message>
    <message>
        <source>Tags as &amp;CSV…</source>
        <translation>Etiquetas como &amp;CSV…</translation>
    </message>
    <message>
        <source>Export: there is no map yet</source>
        <translation>Exportar: todavía no hay ningún mapa</translation>
    </message>
    <message>
        <source>map PNG</source>
        <translation>el mapa PNG</translation>
    </message>
    <message>
        <source>map PGM + YAML</source>
        <translation>el mapa PGM + YAML</translation>
    </message>
    <message>
        <source>Export: there is no trajectory yet</source>
        <translation>Exportar: todavía no hay ninguna trayectoria</translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation>la trayectoria</translation>
    </message>
    <message>
        <source>tag table</source>
        <translation>la tabla de etiquetas</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <source>Export: another export is still being written</source>
        <translation>Exportar: todavía se está escribiendo otra exportación</translation>
    </message>
    <message>
        <source>Writing %1 to %2…</source>
        <translation>Escribiendo %1 en %2…</translation>
    </message>
    <message>
        <source>Exported %1 to %2</source>
        <translation>Se exportó %1 a %2</translation>
    </message>
    <message>
        <source>Export of %1 failed: %2</source>
        <translation>Error al exportar %1: %2</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Error de exportación</translation>
    </message>
    <message>
        <source>Could not export the %1:
%2</source>
        <translation>No se pudo exportar %1:
%2</translation>
    </message>
    <message>
        <source>Export map as PNG or SVG</source>
        <translation>Exportar mapa como PNG o SVG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Imágenes PNG (*.png)</translation>
    </message>
    <message>
        <source>Export map as PGM + YAML</source>
        <translation>Exportar mapa como PGM + YAML</translation>
    </message>
    <message>
        <source>PGM images (*.pgm)</source>
        <translation>Imágenes PGM (*.pgm)</translation>
    </message>
    <message>
        <source>Export trajectory</source>
        <translation>Exportar trayectoria</translation>
    </message>
    <message>
        <source>Export tags as CSV</source>
        <translation>Exportar etiquetas como CSV</translation>
    </message>
    <message>
        <source>Tag tables (*.csv)</source>
        <translation>Tablas de etiquetas (*.csv)</translation>
    </message>
    <message>
        <source>robot path</source>
        <translation>trayectoria del robot</translation>
    </message>
    <message>
        <source>RFID tag</source>
        <translation>etiqueta RFID</translation>
    </message>
    <message>
        <source>cell</source>
        <translation>celda</translation>
    </message>
    <message>
        <source>map SVG</source>
        <translation>el mapa SVG</translation>
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation>Dibujos SVG (*.svg)</translation>
    </message>
    <message>
        <source>SLAM-R map, %1</source>
        <translation>Mapa SLAM-R, %1</translation>
    </message>
    <message>
        <source>SLAM-R trajectories (*.txt)</source>
        <translation>Trayectorias SLAM-R (*.txt)</translation>
    </message>
    <message>
        <source>TUM trajectories, for evo (*.tum)</source>
        <translation>Trayectorias TUM, para evo (*.tum)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>slamr::LogConsole</name>
    <message>
        <source>Log</source>
        <translation>Registro</translation>
    </message>
</context>
<context>
    <name>slamr::MainWindow</name>
    <message>
        <source>SLAM-R Workstation</source>
        <translation>Estación SLAM-R</translation>
    </message>
    <message>
        <source>settings: %1</source>
        <translation>ajustes: %1</translation>
    </message>
    <message>
        <source>Ready. File → Open CARMEN log… replays a log through the SLAM worker.</source>
        <translation>Listo. Archivo → Abrir registro CARMEN… reproduce un registro a través del SLAM.</translation>
    </message>
    <message>
        <source>Laser (URG, SCIP 2.0)</source>
        <translation>Láser (URG, SCIP 2.0)</translation>
    </message>
    <message>
        <source>RFID reader (ID-12)</source>
        <translation>Lector RFID (ID-12)</translation>
    </message>
    <message>
        <source>Base (P2OS)</source>
        <translation>Base (P2OS)</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Dispositivos</translation>
    </message>
    <message>
        <source>Teleop</source>
        <translation>Teleoperación</translation>
    </message>
    <message>
        <source>Tags</source>
        <translation>Etiquetas</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Open CARMEN log…</source>
        <translation>&amp;Abrir registro CARMEN…</translation>
    </message>
    <message>
        <source>&amp;Stop replay</source>
        <translation>&amp;Detener reproducción</translation>
    </message>
    <message>
        <source>&amp;Import tags…</source>
        <translation>&amp;Importar etiquetas…</translation>
    </message>
    <message>
        <source>&amp;Export tags…</source>
        <translation>&amp;Exportar etiquetas…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Fit to content</source>
        <translation>&amp;Ajustar al contenido</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <source>Follow the &amp;robot</source>
        <translation>Seguir al &amp;robot</translation>
    </message>
    <message>
        <source>SLAM input queue full: %1 measurement(s) dropped so far</source>
        <translation>Cola de entrada del SLAM llena: %1 medida(s) descartada(s) hasta ahora</translation>
    </message>
    <message>
        <source>replaying %1</source>
        <translation>reproduciendo %1</translation>
    </message>
    <message>
        <source>Replaying %1</source>
        <translation>Reproduciendo %1</translation>
    </message>
    <message>
        <source>replay of %1 stopped</source>
        <translation>reproducción de %1 detenida</translation>
    </message>
    <message>
        <source>replayed %1</source>
        <translation>%1 reproducido</translation>
    </message>
    <message>
        <source>%1: %2 measurements replayed%3</source>
        <translation>%1: %2 medidas reproducidas%3</translation>
    </message>
    <message>
        <source> (stopped)</source>
        <translation> (detenido)</translation>
    </message>
    <message>
        <source>Could not open %1 (see the log)</source>
        <translation>No se pudo abrir %1 (ver el registro)</translation>
    </message>
    <message>
        <source>Open CARMEN log</source>
        <translation>Abrir registro CARMEN</translation>
    </message>
    <message>
        <source>CARMEN logs (*.clf *.log *.carmen);;All files (*)</source>
        <translation>Registros CARMEN (*.clf *.log *.carmen);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Simulate…</source>
        <translation>Simular…</translation>
    </message>
    <message>
        <source>Run the built-in simulator (slamr sim) and connect every device to it</source>
        <translation>Ejecutar el simulador integrado (slamr sim) y conectar a él todos los dispositivos</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Preferencias…</translation>
    </message>
    <message>
        <source>&amp;Devices</source>
        <translation>&amp;Dispositivos</translation>
    </message>
    <message>
        <source>&amp;Simulate…</source>
        <translation>&amp;Simular…</translation>
    </message>
    <message>
        <source>&amp;Disconnect all</source>
        <translation>&amp;Desconectar todo</translation>
    </message>
    <message>
        <source>Preferences saved; SLAM options apply from the next replay or session.</source>
        <translation>Preferencias guardadas; las opciones del SLAM se aplican a partir de la próxima reproducción o sesión.</translation>
    </message>
    <message>
        <source>seeking to %1 s</source>
        <translation>saltando a %1 s</translation>
    </message>
    <message>
        <source>Mapping continues in session %1 (File → New session starts a fresh map)</source>
        <translation>El mapeo continúa en la sesión %1 (Archivo → Nueva sesión empieza un mapa nuevo)</translation>
    </message>
    <message>
        <source>simulating %1</source>
        <translation>simulando %1</translation>
    </message>
    <message>
        <source>Simulator running: world %1</source>
        <translation>Simulador en marcha: mundo %1</translation>
    </message>
    <message>
        <source>opening %1…</source>
        <translation>abriendo %1…</translation>
    </message>
    <message>
        <source>could not open %1</source>
        <translation>no se pudo abrir %1</translation>
    </message>
    <message>
        <source>new session</source>
        <translation>nueva sesión</translation>
    </message>
    <message>
        <source>session %1</source>
        <translation>sesión %1</translation>
    </message>
    <message>
        <source>rebuilding the session %1%</source>
        <translation>reconstruyendo la sesión %1%</translation>
    </message>
    <message>
        <source>Session rebuilt from %1 measurement(s)%2</source>
        <translation>Sesión reconstruida a partir de %1 medida(s)%2</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simular</translation>
    </message>
    <message>
        <source>The robot follows the world&apos;s drive script</source>
        <translation>El robot sigue el guion de conducción del mundo</translation>
    </message>
    <message>
        <source>World</source>
        <translation>Mundo</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>World %1 ships no drive script: drive it with the teleop pad</source>
        <translation>El mundo %1 no incluye guion de conducción: conduzca con el panel de teleoperación</translation>
    </message>
    <message>
        <source>devices disconnected</source>
        <translation>dispositivos desconectados</translation>
    </message>
    <message>
        <source>saving %1…</source>
        <translation>guardando %1…</translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation>%1 guardado</translation>
    </message>
    <message>
        <source>could not save %1</source>
        <translation>no se pudo guardar %1</translation>
    </message>
    <message>
        <source>Session rebuilt: the same map and trajectory as saved (%1 poses)</source>
        <translation>Sesión reconstruida: el mismo mapa y la misma trayectoria que los guardados (%1 poses)</translation>
    </message>
    <message>
        <source>The rebuild of this session differs from the saved map by up to %1 mm and %2° (%3 poses compared). The saved map stays on screen; connecting the devices continues from the rebuilt estimate.</source>
        <translation>La reconstrucción de esta sesión difiere del mapa guardado hasta %1 mm y %2° (%3 poses comparadas). El mapa guardado sigue en pantalla; al conectar los dispositivos se continúa desde la estimación reconstruida.</translation>
    </message>
    <message>
        <source>session %1: saved map shown (rebuild differs)</source>
        <translation>sesión %1: se muestra el mapa guardado (la reconstrucción difiere)</translation>
    </message>
    <message>
        <source>localising…</source>
        <translation>localizando…</translation>
    </message>
    <message>
        <source>localising… (the robot is being placed in %1&apos;s map)</source>
        <translation>localizando… (se está situando el robot en el mapa de %1)</translation>
    </message>
    <message>
        <source>Localising the robot in session %1 before mapping goes on</source>
        <translation>Localizando el robot en la sesión %1 antes de seguir mapeando</translation>
    </message>
    <message>
        <source>not localised</source>
        <translation>sin localizar</translation>
    </message>
    <message>
        <source>not localised: nothing of this run is mapped</source>
        <translation>sin localizar: no se mapea nada de este recorrido</translation>
    </message>
    <message>
        <source>localised (score %1)</source>
        <translation>localizado (puntuación %1)</translation>
    </message>
    <message>
        <source>not localised: nothing is mapped (start the robot again, or File ▸ New session)</source>
        <translation>sin localizar: no se mapea nada (arranque el robot de nuevo, o Archivo ▸ Nueva sesión)</translation>
    </message>
</context>
<context>
    <name>slamr::MapCanvas</name>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message numerus="yes">
        <source>%n tag name(s) hidden at this zoom: zoom in to read them</source>
        <translation>
            <numerusform>%n nombre de etiqueta oculto a este zoom: acerque para leerlo</numerusform>
            <numerusform>%n nombres de etiquetas ocultos a este zoom: acerque para leerlos</numerusform>
        </translation>
    </message>
    <message>
        <source>Go to %1</source>
        <translation>Ir a %1</translation>
    </message>
    <message>
        <source>Go here</source>
        <translation>Ir aquí</translation>
    </message>
    <message>
        <source>Send the robot to (%1, %2) m</source>
        <translation>Enviar el robot a (%1, %2) m</translation>
    </message>
</context>
<context>
    <name>slamr::NavigationController</name>
    <message>
        <source>Go to: no tag %1 in the table</source>
        <translation>Ir a: no hay ninguna etiqueta %1 en la tabla</translation>
    </message>
    <message>
        <source>Navigating to tag %1</source>
        <translation>Navegando hacia la etiqueta %1</translation>
    </message>
    <message>
        <source>Navigating to (%1, %2) m</source>
        <translation>Navegando hacia (%1, %2) m</translation>
    </message>
    <message>
        <source>Exploring</source>
        <translation>Explorando</translation>
    </message>
    <message>
        <source>Navigation needs a base: connect one or start the simulator</source>
        <translation>La navegación necesita una base: conecte una o inicie el simulador</translation>
    </message>
    <message>
        <source>Navigation cancelled</source>
        <translation>Navegación cancelada</translation>
    </message>
    <message>
        <source>Navigation stopped: emergency stop</source>
        <translation>Navegación detenida: parada de emergencia</translation>
    </message>
    <message>
        <source>Navigation cancelled: the operator took over</source>
        <translation>Navegación cancelada: el operador tomó el control</translation>
    </message>
    <message>
        <source>Navigation: goal reached</source>
        <translation>Navegación: destino alcanzado</translation>
    </message>
    <message>
        <source>Navigation failed: %1</source>
        <translation>La navegación falló: %1</translation>
    </message>
</context>
<context>
    <name>slamr::NavigationUi</name>
    <message>
        <source>&amp;Explore</source>
        <translation>&amp;Explorar</translation>
    </message>
    <message>
        <source>Drive to frontier after frontier until the map has no open edge, then come back</source>
        <translation>Ir de frontera en frontera hasta que el mapa no tenga bordes abiertos, y volver</translation>
    </message>
    <message>
        <source>&amp;Cancel navigation</source>
        <translation>&amp;Cancelar la navegación</translation>
    </message>
    <message>
        <source>Stop the robot and forget the goal (Esc)</source>
        <translation>Detener el robot y olvidar el destino (Esc)</translation>
    </message>
    <message>
        <source>E&amp;mergency stop</source>
        <translation>Parada de e&amp;mergencia</translation>
    </message>
    <message>
        <source>Zero velocity, the base&apos;s emergency stop, navigation cancelled (Space)</source>
        <translation>Velocidad cero, parada de emergencia de la base, navegación cancelada (Espacio)</translation>
    </message>
    <message>
        <source>Navigation</source>
        <translation>Navegación</translation>
    </message>
    <message>
        <source>&amp;Navigate</source>
        <translation>&amp;Navegar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
</context>
<context>
    <name>slamr::PreferencesDialog</name>
    <message>
        <source>As fast as possible</source>
        <translation>Lo más rápido posible</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Preferencias</translation>
    </message>
    <message>
        <source>SLAM</source>
        <translation>SLAM</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Dispositivos</translation>
    </message>
    <message>
        <source>General</source>
        <translation>General</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>Restaurar valores predeterminados</translation>
    </message>
    <message>
        <source>Put every SLAM option back to the value docs/algorithm.md measured</source>
        <translation>Devolver cada opción del SLAM al valor medido en docs/algorithm.md</translation>
    </message>
    <message>
        <source>Changes apply from the next replay, simulation or device session.</source>
        <translation>Los cambios se aplican a partir de la próxima reproducción, simulación o sesión con dispositivos.</translation>
    </message>
    <message>
        <source>What the device panels start with; you can still change them there before connecting.</source>
        <translation>Valores con los que empiezan los paneles de dispositivos; aún puede cambiarlos allí antes de conectar.</translation>
    </message>
    <message>
        <source>e.g. /dev/ttyACM0</source>
        <translation>p. ej. /dev/ttyACM0</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Puerto</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baudios</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Predeterminado del sistema</translation>
    </message>
    <message>
        <source>The language changes the next time the workstation starts.</source>
        <translation>El idioma cambiará la próxima vez que se inicie la estación.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Idioma</translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation>Velocidad de reproducción</translation>
    </message>
    <message>
        <source>The speed a new replay starts at; the replay bar changes it while replaying.</source>
        <translation>Velocidad con la que empieza una nueva reproducción; la barra de reproducción la cambia durante la reproducción.</translation>
    </message>
    <message>
        <source>Seed: a whole number from 0 to 18446744073709551615</source>
        <translation>Semilla: un número entero de 0 a 18446744073709551615</translation>
    </message>
</context>
<context>
    <name>slamr::ReplayBar</name>
    <message>
        <source>Replay</source>
        <translation>Reproducción</translation>
    </message>
    <message>
        <source>Replay speed, in multiples of the log&apos;s own time</source>
        <translation>Velocidad de reproducción, en múltiplos del tiempo propio del registro</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>Lo más rápido posible</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Drag to seek: the map is rebuilt from the start of the log up to there</source>
        <translation>Arrastre para desplazarse: el mapa se reconstruye desde el inicio del registro hasta ese punto</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Reproducir</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Go on replaying</source>
        <translation>Continuar la reproducción</translation>
    </message>
    <message>
        <source>Hold the replay where it is</source>
        <translation>Pausar la reproducción en el punto actual</translation>
    </message>
</context>
<context>
    <name>slamr::SessionController</name>
    <message>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation>no se puede crear la carpeta %1</translation>
    </message>
    <message>
        <source>%1 is in use by another workstation</source>
        <translation>%1 está en uso por otra estación</translation>
    </message>
    <message>
        <source>Cannot record the session: %1</source>
        <translation>No se puede grabar la sesión: %1</translation>
    </message>
    <message>
        <source>Discarded the unclosed recording %1</source>
        <translation>Se descartó la grabación sin cerrar %1</translation>
    </message>
    <message>
        <source>Cannot recover %1: %2</source>
        <translation>No se puede recuperar %1: %2</translation>
    </message>
    <message>
        <source>Recovered %1 measurement(s) and %2 tag(s) from %3</source>
        <translation>Se recuperaron %1 medida(s) y %2 etiqueta(s) de %3</translation>
    </message>
    <message>
        <source>Cannot start a new session: %1</source>
        <translation>No se puede iniciar una nueva sesión: %1</translation>
    </message>
    <message>
        <source>Cannot open the session %1: %2</source>
        <translation>No se puede abrir la sesión %1: %2</translation>
    </message>
    <message>
        <source>Cannot open the session: %1</source>
        <translation>No se puede abrir la sesión: %1</translation>
    </message>
    <message>
        <source>Opened %1: %2 measurement(s), %3 tag(s)</source>
        <translation>Abierto %1: %2 medida(s), %3 etiqueta(s)</translation>
    </message>
    <message>
        <source>Devices started before the session was rebuilt: mapping goes on from the part replayed so far</source>
        <translation>Los dispositivos se iniciaron antes de reconstruir la sesión: el mapeo continúa desde la parte reproducida hasta ahora</translation>
    </message>
    <message>
        <source>session.slamr</source>
        <translation>sesion.slamr</translation>
    </message>
    <message>
        <source>Cannot save the session: %1</source>
        <translation>No se puede guardar la sesión: %1</translation>
    </message>
    <message>
        <source>Session saved to %1</source>
        <translation>Sesión guardada en %1</translation>
    </message>
    <message>
        <source>start a new session</source>
        <translation>iniciar una sesión nueva</translation>
    </message>
    <message>
        <source>open %1</source>
        <translation>abrir %1</translation>
    </message>
    <message>
        <source>A save to %1 is under way: %2 is not saved now</source>
        <translation>Ya se está guardando en %1: %2 no se guarda ahora</translation>
    </message>
    <message>
        <source>Saving the session to %1…</source>
        <translation>Guardando la sesión en %1…</translation>
    </message>
    <message>
        <source>Cannot %1 while the session is being saved to %2: try again when the save has finished</source>
        <translation>No se puede %1 mientras la sesión se guarda en %2: inténtelo de nuevo cuando termine el guardado</translation>
    </message>
</context>
<context>
    <name>slamr::SessionMenu</name>
    <message>
        <source>&amp;New session</source>
        <translation>&amp;Nueva sesión</translation>
    </message>
    <message>
        <source>Open &amp;session…</source>
        <translation>A&amp;brir sesión…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;recientes</translation>
    </message>
    <message>
        <source>S&amp;ave session</source>
        <translation>&amp;Guardar sesión</translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation>Guardar sesión &amp;como…</translation>
    </message>
    <message>
        <source>%1[*] — SLAM-R Workstation</source>
        <translation>%1[*] — Estación SLAM-R</translation>
    </message>
</context>
<context>
    <name>slamr::SimLauncher</name>
    <message>
        <source>cannot start %1: %2</source>
        <translation>no se puede iniciar %1: %2</translation>
    </message>
    <message>
        <source>the slamr binary was found neither beside the workstation nor in PATH</source>
        <translation>no se encontró el binario slamr ni junto a la estación ni en el PATH</translation>
    </message>
    <message>
        <source>the simulator exited (code %1) before it was ready: %2</source>
        <translation>el simulador terminó (código %1) antes de estar listo: %2</translation>
    </message>
    <message>
        <source>the simulator crashed</source>
        <translation>el simulador se cerró inesperadamente</translation>
    </message>
</context>
<context>
    <name>slamr::StatusBarController</name>
    <message>
        <source>idle, not recording</source>
        <translation>en espera, sin grabar</translation>
    </message>
    <message>
        <source>map —</source>
        <translation>mapa —</translation>
    </message>
    <message>
        <source>cursor —</source>
        <translation>cursor —</translation>
    </message>
    <message>
        <source>t %1 s  x %2 m  y %3 m  θ %4°</source>
        <translation>t %1 s  x %2 m  y %3 m  θ %4°</translation>
    </message>
    <message>
        <source>scans %1 Hz</source>
        <translation>barridos %1 Hz</translation>
    </message>
    <message>
        <source>queue %1/%2, dropped %3</source>
        <translation>cola %1/%2, descartadas %3</translation>
    </message>
    <message>
        <source>map %1×%2 cells (%3×%4 m)</source>
        <translation>mapa %1×%2 celdas (%3×%4 m)</translation>
    </message>
    <message>
        <source>cursor %1, %2 m</source>
        <translation>cursor %1, %2 m</translation>
    </message>
    <message>
        <source>paused at %1 %</source>
        <translation>en pausa al %1 %</translation>
    </message>
    <message>
        <source>replaying %1 %</source>
        <translation>reproduciendo %1 %</translation>
    </message>
</context>
<context>
    <name>slamr::TagPanel</name>
    <message>
        <source>Add…</source>
        <translation>Añadir…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>Importar…</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportar…</translation>
    </message>
    <message>
        <source>Cannot import %1: %2</source>
        <translation>No se puede importar %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>Imported tags from %1 (%n bad line(s))</source>
        <translation>
            <numerusform>Etiquetas importadas de %1 (%n línea errónea)</numerusform>
            <numerusform>Etiquetas importadas de %1 (%n líneas erróneas)</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot export to %1: %2</source>
        <translation>No se puede exportar a %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n tag(s) to %1</source>
        <translation>
            <numerusform>%n etiqueta exportada a %1</numerusform>
            <numerusform>%n etiquetas exportadas a %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Add tag</source>
        <translation>Añadir etiqueta</translation>
    </message>
    <message>
        <source>Tag ID (as the reader reports it):</source>
        <translation>ID de la etiqueta (como la informa el lector):</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nombre:</translation>
    </message>
    <message>
        <source>Tag %1 is already in the table</source>
        <translation>La etiqueta %1 ya está en la tabla</translation>
    </message>
    <message>
        <source>Import tags</source>
        <translation>Importar etiquetas</translation>
    </message>
    <message>
        <source>Tag tables (*.csv);;All files (*)</source>
        <translation>Tablas de etiquetas (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Export tags</source>
        <translation>Exportar etiquetas</translation>
    </message>
    <message>
        <source>Tag tables (*.csv)</source>
        <translation>Tablas de etiquetas (*.csv)</translation>
    </message>
    <message>
        <source>Tag %1 was read by the reader: it stays on the map (only a name can be deleted)</source>
        <translation>El lector leyó la etiqueta %1: sigue en el mapa (solo se puede borrar su nombre)</translation>
    </message>
    <message>
        <source>Go to %1</source>
        <translation>Ir a %1</translation>
    </message>
    <message>
        <source>Not on the map yet: the reader has not seen this tag</source>
        <translation>Aún no está en el mapa: el lector no ha visto esta etiqueta</translation>
    </message>
</context>
<context>
    <name>slamr::TagTableModel</name>
    <message>
        <source>Rename tag %1</source>
        <translation>Renombrar etiqueta %1</translation>
    </message>
    <message>
        <source>Add tag %1</source>
        <translation>Añadir etiqueta %1</translation>
    </message>
    <message>
        <source>Delete tag %1</source>
        <translation>Eliminar etiqueta %1</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>Reads</source>
        <translation>Lecturas</translation>
    </message>
    <message>
        <source>Last seen</source>
        <translation>Última lectura</translation>
    </message>
    <message>
        <source>Moved</source>
        <translation>Movida</translation>
    </message>
    <message>
        <source>moved %1 m at %2</source>
        <translation>movida %1 m a las %2</translation>
    </message>
    <message>
        <source>%1: from (%2, %3) to (%4, %5)</source>
        <translation>%1: de (%2, %3) a (%4, %5)</translation>
    </message>
    <message>
        <source>Import tags from %1</source>
        <translation>Importar etiquetas de %1</translation>
    </message>
    <message>
        <source>%1 s after the run began</source>
        <translation>%1 s después del inicio del recorrido</translation>
    </message>
</context>
<context>
    <name>slamr::TeleopPad</name>
    <message>
        <source>STOP</source>
        <translation>PARAR</translation>
    </message>
    <message>
        <source>Emergency stop (Space)</source>
        <translation>Parada de emergencia (Espacio)</translation>
    </message>
    <message>
        <source>measured: —</source>
        <translation>medido: —</translation>
    </message>
    <message>
        <source>Click here, then drive with the arrow keys or WASD.</source>
        <translation>Haga clic aquí y conduzca con las flechas o WASD.</translation>
    </message>
    <message>
        <source>measured: %1 m/s, %2 rad/s</source>
        <translation>medido: %1 m/s, %2 rad/s</translation>
    </message>
    <message>
        <source>speed limit: %1 m/s</source>
        <translation>límite de velocidad: %1 m/s</translation>
    </message>
    <message>
        <source>commanded: %1 m/s, %2 rad/s</source>
        <translation>ordenado: %1 m/s, %2 rad/s</translation>
    </message>
</context>
<context>
    <name>slamr::TimeText</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>slamr::Workstation</name>
    <message>
        <source>Simulate: %1</source>
        <translation>Simular: %1</translation>
    </message>
    <message>
        <source>%1 tag name(s) suggested by world %2</source>
        <translation>%1 nombre(s) de etiqueta sugerido(s) por el mundo %2</translation>
    </message>
</context>
<context>
    <name>slamr::devices::DeviceDriver</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>no se puede abrir %1: %2</translation>
    </message>
    <message>
        <source>%1: opened %2</source>
        <translation>%1: %2 abierto</translation>
    </message>
    <message>
        <source>no data from %1 for %2 s</source>
        <translation>sin datos de %1 durante %2 s</translation>
    </message>
    <message>
        <source>link lost on %1: %2</source>
        <translation>enlace perdido en %1: %2</translation>
    </message>
    <message>
        <source>%1: %2 (ignored)</source>
        <translation>%1: %2 (ignorado)</translation>
    </message>
</context>
<context>
    <name>slamr::devices::HokuyoDriver</name>
    <message>
        <source>no valid SCIP 2.0 reply on %1 after %2 attempts</source>
        <translation>ninguna respuesta SCIP 2.0 válida en %1 tras %2 intentos</translation>
    </message>
    <message>
        <source>MD stream ended with status %1</source>
        <translation>el flujo MD terminó con el estado %1</translation>
    </message>
    <message>
        <source>laser: VV: %1</source>
        <translation>laser: VV: %1</translation>
    </message>
    <message>
        <source>laser: PP: %1</source>
        <translation>laser: PP: %1</translation>
    </message>
    <message>
        <source>laser reports: %1</source>
        <translation>el láser informa: %1</translation>
    </message>
    <message>
        <source>laser did not switch on (BM status %1)</source>
        <translation>el láser no se encendió (estado BM %1)</translation>
    </message>
    <message>
        <source>laser: %1</source>
        <translation>laser: %1</translation>
    </message>
</context>
<context>
    <name>slamr::devices::Id12Driver</name>
    <message>
        <source>rfid: bad checksum in frame for %1</source>
        <translation>rfid: suma de comprobación errónea en la trama de %1</translation>
    </message>
</context>
<context>
    <name>slamr::devices::PioneerDriver</name>
    <message>
        <source>no SYNC echo on %1 after %2 attempts</source>
        <translation>ningún eco SYNC en %1 tras %2 intentos</translation>
    </message>
    <message>
        <source>base: connected to %1 (%2 %3)</source>
        <translation>base: conectada a %1 (%2 %3)</translation>
    </message>
    <message>
        <source>the robot controller was reset</source>
        <translation>el controlador del robot se reinició</translation>
    </message>
    <message>
        <source>base: CONFIG: %1</source>
        <translation>base: CONFIG: %1</translation>
    </message>
    <message>
        <source>base: reconnected, odometry continues from the last reading</source>
        <translation>base: reconectada, la odometría continúa desde la última lectura</translation>
    </message>
    <message>
        <source>base: the robot&apos;s speed limits %1 m/s, %2 deg/s</source>
        <translation>base: límites de velocidad del robot %1 m/s, %2 °/s</translation>
    </message>
</context>
</TS>
