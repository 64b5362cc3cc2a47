<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR" sourcelanguage="en">
  <context>
    <name>uavcoverage</name>
    <message>
      <source>{count} UAV(s), mission time {minutes:.1f} min. UAV Coverage Planner.</source>
      <translation>{count} VANT(s), tempo de missão de {minutes:.1f} min. UAV Coverage Planner.</translation>
    </message>
    <message>
      <source>Base</source>
      <translation>Base</translation>
    </message>
    <message>
      <source>Survey area</source>
      <translation>Área do levantamento</translation>
    </message>
    <message>
      <source>Row {row} start, camera on</source>
      <translation>Início da faixa {row}, câmera ligada</translation>
    </message>
    <message>
      <source>UAV {k} — {name}</source>
      <translation>VANT {k} — {name}</translation>
    </message>
    <message>
      <source>Route of {name}</source>
      <translation>Rota de {name}</translation>
    </message>
    <message>
      <source>Launch: {minutes:.1f} min after the start of the mission</source>
      <translation>Lançamento: {minutes:.1f} min após o início da missão</translation>
    </message>
    <message>
      <source>Landing: {minutes:.1f} min</source>
      <translation>Pouso: {minutes:.1f} min</translation>
    </message>
    <message>
      <source>Flight time: {minutes:.1f} min</source>
      <translation>Tempo de voo: {minutes:.1f} min</translation>
    </message>
    <message>
      <source>Battery use: {percent:.0f} %</source>
      <translation>Uso da bateria: {percent:.0f} %</translation>
    </message>
    <message>
      <source>Length: {km:.2f} km</source>
      <translation>Comprimento: {km:.2f} km</translation>
    </message>
    <message>
      <source>Rows in flight order: {rows}</source>
      <translation>Faixas na ordem de voo: {rows}</translation>
    </message>
    <message>
      <source>Row {row} end, camera off</source>
      <translation>Fim da faixa {row}, câmera desligada</translation>
    </message>
    <message>
      <source>ETA: {minutes:.1f} min</source>
      <translation>Chegada prevista (ETA): {minutes:.1f} min</translation>
    </message>
    <message>
      <source>Altitude: {metres:.1f} m above the launch point</source>
      <translation>Altura: {metres:.1f} m acima do ponto de lançamento</translation>
    </message>
    <message>
      <source>Colour {colour} is not of the form #rrggbb (for example #e41a1c).</source>
      <translation>A cor {colour} não está no formato #rrggbb (por exemplo, #e41a1c).</translation>
    </message>
    <message>
      <source>Colour opacity must be between 0 and 255, got {alpha}.</source>
      <translation>A opacidade da cor deve estar entre 0 e 255; foi recebido {alpha}.</translation>
    </message>
    <message>
      <source>{name} covers no row: there is no mission to write.</source>
      <translation>{name} não cobre nenhuma faixa: não há missão para gravar.</translation>
    </message>
    <message>
      <source>{name} has no flight time or length, so its cruise speed is unknown: give the speed.</source>
      <translation>{name} não tem tempo de voo nem comprimento, então sua velocidade de cruzeiro é desconhecida: informe a velocidade.</translation>
    </message>
    <message>
      <source>mission</source>
      <translation>missão</translation>
    </message>
    <message>
      <source>Could not write {path} ({reason}). Choose a folder that exists and that you may write to.</source>
      <translation>Não foi possível gravar {path} ({reason}). Escolha uma pasta que exista e na qual você tenha permissão de escrita.</translation>
    </message>
    <message>
      <source>Point ({lon}, {lat}) is not a WGS84 longitude/latitude in degrees: reproject to EPSG:4326 before exporting.</source>
      <translation>O ponto ({lon}, {lat}) não está em longitude/latitude WGS84 em graus: reprojete para EPSG:4326 antes de exportar.</translation>
    </message>
    <message>
      <source>An area ring needs at least three distinct corners.</source>
      <translation>Um anel da área precisa de pelo menos três vértices distintos.</translation>
    </message>
    <message>
      <source>Waypoint {seq} is of kind {kind}; it must be base, row_start or row_end.</source>
      <translation>O ponto de passagem {seq} é do tipo {kind}; ele deve ser base, row_start ou row_end.</translation>
    </message>
    <message>
      <source>Waypoint {seq} starts or ends a row but names no row.</source>
      <translation>O ponto de passagem {seq} inicia ou termina uma faixa, mas não indica qual faixa.</translation>
    </message>
    <message>
      <source>Waypoint {seq} has no valid altitude.</source>
      <translation>O ponto de passagem {seq} não tem uma altura válida.</translation>
    </message>
    <message>
      <source>UAV numbers start at 1, got {k}.</source>
      <translation>A numeração dos VANTs começa em 1, mas foi recebido {k}.</translation>
    </message>
    <message>
      <source>Colour {colour} of {name} is not of the form #rrggbb.</source>
      <translation>A cor {colour} de {name} não está no formato #rrggbb.</translation>
    </message>
    <message>
      <source>The route of {name} must start and end at the base.</source>
      <translation>A rota de {name} deve começar e terminar na base.</translation>
    </message>
    <message>
      <source>The route of {name} must fly each row from its row_start straight to its row_end.</source>
      <translation>A rota de {name} deve percorrer cada faixa em linha reta, do seu row_start até o seu row_end.</translation>
    </message>
    <message>
      <source>The photo trigger distance must be more than 0 m, got {value}.</source>
      <translation>A distância de disparo da câmera deve ser maior que 0 m; foi recebido {value}.</translation>
    </message>
    <message>
      <source>The cruise speed must be more than 0 m/s, got {value}.</source>
      <translation>A velocidade de cruzeiro deve ser maior que 0 m/s; foi recebido {value}.</translation>
    </message>
    <message>
      <source>INPUT has no polygon with an area: every geometry is empty, null or of zero area. Choose a polygon layer (or select at least one polygon).</source>
      <translation>INPUT não tem nenhum polígono com área: todas as geometrias são vazias, nulas ou de área zero. Escolha uma camada de polígonos (ou selecione pelo menos um polígono).</translation>
    </message>
    <message>
      <source>Feature {index} had an invalid geometry ({reason}); it was repaired.</source>
      <translation>A feição {index} tinha uma geometria inválida ({reason}); ela foi corrigida.</translation>
    </message>
    <message>
      <source>ALTITUDE must be more than 0 m above the ground.</source>
      <translation>ALTITUDE deve ser maior que 0 m acima do solo.</translation>
    </message>
    <message>
      <source>SENSOR_WIDTH must be more than 0 mm (the camera sensor's width).</source>
      <translation>SENSOR_WIDTH deve ser maior que 0 mm (a largura do sensor da câmera).</translation>
    </message>
    <message>
      <source>FOCAL_LENGTH must be more than 0 mm (the lens focal length).</source>
      <translation>FOCAL_LENGTH deve ser maior que 0 mm (a distância focal da lente).</translation>
    </message>
    <message>
      <source>SENSOR_HEIGHT must be more than 0 mm, or left empty.</source>
      <translation>SENSOR_HEIGHT deve ser maior que 0 mm ou ficar vazio.</translation>
    </message>
    <message>
      <source>IMAGE_WIDTH must be more than 0 pixels, or left empty.</source>
      <translation>IMAGE_WIDTH deve ser maior que 0 pixels ou ficar vazio.</translation>
    </message>
    <message>
      <source>{parameter} must be from 0 to less than 100 % (it is {value}).</source>
      <translation>{parameter} deve ser maior ou igual a 0 e menor que 100 % (valor informado: {value}).</translation>
    </message>
    <message>
      <source>The INPUT area is empty: select or draw at least one polygon.</source>
      <translation>A área INPUT está vazia: selecione ou desenhe pelo menos um polígono.</translation>
    </message>
    <message>
      <source>The INPUT area lies outside what its CRS can transform; check the layer's CRS.</source>
      <translation>A área INPUT fica fora do domínio que o seu SRC consegue transformar; verifique o SRC da camada.</translation>
    </message>
    <message>
      <source>The CRS of the INPUT layer is not understood ({reason}); assign the layer a valid CRS.</source>
      <translation>O SRC da camada INPUT não foi reconhecido ({reason}); atribua à camada um SRC válido.</translation>
    </message>
    <message>
      <source>The INPUT area has no surface (zero area): give a polygon that encloses ground.</source>
      <translation>A área INPUT não tem superfície (área zero): forneça um polígono que delimite uma área no terreno.</translation>
    </message>
    <message>
      <source>The image footprint must be more than 0 m wide: check ALTITUDE and the camera.</source>
      <translation>A largura imageada deve ser maior que 0 m: verifique ALTITUDE e a câmera.</translation>
    </message>
    <message>
      <source>No sweep line crosses the area: its parts lie between the lines. Lower ALTITUDE or SIDE_OVERLAP, or choose another SWEEP_ANGLE.</source>
      <translation>Nenhuma linha de varredura cruza a área: suas partes ficam entre as linhas. Reduza ALTITUDE ou SIDE_OVERLAP, ou escolha outro SWEEP_ANGLE.</translation>
    </message>
    <message>
      <source>No INPUT area was given: select a polygon layer.</source>
      <translation>Nenhuma área INPUT foi informada: selecione uma camada de polígonos.</translation>
    </message>
    <message>
      <source>The INPUT area has coordinates that are not numbers.</source>
      <translation>A área INPUT tem coordenadas que não são números.</translation>
    </message>
    <message>
      <source>SWEEP_ANGLE must be a number of degrees clockwise from north.</source>
      <translation>SWEEP_ANGLE deve ser um número de graus no sentido horário a partir do norte.</translation>
    </message>
    <message>
      <source>The area needs {count:.0f} rows with a {footprint:.1f} m wide image footprint, more than the limit of {limit}. A higher ALTITUDE, less SIDE_OVERLAP or a smaller area fixes it.</source>
      <translation>A área precisa de {count:.0f} faixas com uma largura imageada de {footprint:.1f} m, mais que o limite de {limit}. Uma ALTITUDE maior, menos SIDE_OVERLAP ou uma área menor resolve isso.</translation>
    </message>
    <message>
      <source>AREA_MODE must be "exact" or "hull", not "{mode}".</source>
      <translation>AREA_MODE deve ser "exact" ou "hull", e não "{mode}".</translation>
    </message>
    <message>
      <source>The area is only {width:.1f} m wide across the rows, no more than one image strip ({strip:.1f} m with the side overlap): one row covers it.</source>
      <translation>A área tem apenas {width:.1f} m de largura na direção transversal às faixas, não mais que a largura de uma imagem ({strip:.1f} m com a sobreposição lateral): uma única faixa a cobre.</translation>
    </message>
    <message>
      <source>The INPUT area must be a polygon, not a {kind}.</source>
      <translation>A área INPUT deve ser um polígono, e não do tipo {kind}.</translation>
    </message>
    <message>
      <source>The area's geometry was invalid ({reason}); it was repaired.</source>
      <translation>A geometria da área era inválida ({reason}); ela foi corrigida.</translation>
    </message>
    <message>
      <source>The fleet is empty: give at least one UAV.</source>
      <translation>A frota está vazia: informe pelo menos um VANT.</translation>
    </message>
    <message>
      <source>OPERATORS must be at least 1 (the people preparing UAVs).</source>
      <translation>OPERATORS deve ser pelo menos 1 (as pessoas que preparam os VANTs).</translation>
    </message>
    <message>
      <source>SETUP_TIME must be zero or more minutes.</source>
      <translation>SETUP_TIME deve ser de zero ou mais minutos.</translation>
    </message>
    <message>
      <source>MAX_UAVS must be at least 1.</source>
      <translation>MAX_UAVS deve ser pelo menos 1.</translation>
    </message>
    <message>
      <source>Speed of {name} must be more than 0 m/s.</source>
      <translation>A velocidade de {name} deve ser maior que 0 m/s.</translation>
    </message>
    <message>
      <source>Maximum flight time of {name} must be more than 0 min.</source>
      <translation>O tempo máximo de voo de {name} deve ser maior que 0 min.</translation>
    </message>
    <message>
      <source>setup delay</source>
      <translation>atraso de preparação</translation>
    </message>
    <message>
      <source>setup start</source>
      <translation>início da preparação</translation>
    </message>
    <message>
      <source>flight time</source>
      <translation>tempo de voo</translation>
    </message>
    <message>
      <source>length</source>
      <translation>comprimento</translation>
    </message>
    <message>
      <source>landing time</source>
      <translation>horário de pouso</translation>
    </message>
    <message>
      <source>UAV {k}: {what} is {reported:.6f}, recomputed {expected:.6f}.</source>
      <translation>VANT {k}: {what} = {reported:.6f}, mas o valor recalculado é {expected:.6f}.</translation>
    </message>
    <message>
      <source>Launch orders are {orders}, not 1 … {count}.</source>
      <translation>As ordens de lançamento são {orders}, e não 1 … {count}.</translation>
    </message>
    <message>
      <source>UAV {k}: operator is {operator}, expected {expected}.</source>
      <translation>VANT {k}: o operador é {operator}, mas era esperado {expected}.</translation>
    </message>
    <message>
      <source>UAV {k} flies {flight:.2f} min, its battery allows {battery:.2f} min.</source>
      <translation>O VANT {k} voa {flight:.2f} min, mas sua bateria permite {battery:.2f} min.</translation>
    </message>
    <message>
      <source>UAV {k}: {count} waypoints cannot be base, row ends in pairs, base.</source>
      <translation>VANT {k}: {count} pontos de passagem não podem formar a sequência base, extremidades de faixa em pares, base.</translation>
    </message>
    <message>
      <source>UAV {k}: its row list does not match its waypoints.</source>
      <translation>VANT {k}: sua lista de faixas não corresponde aos seus pontos de passagem.</translation>
    </message>
    <message>
      <source>UAV {k}: waypoints {a} ({kind_a}, row {row_a}) and {b} ({kind_b}, row {row_b}) are not the two ends of one row.</source>
      <translation>VANT {k}: os pontos de passagem {a} ({kind_a}, faixa {row_a}) e {b} ({kind_b}, faixa {row_b}) não são as duas extremidades de uma mesma faixa.</translation>
    </message>
    <message>
      <source>The mission time is {reported:.3f} s, recomputed {expected:.3f} s.</source>
      <translation>O tempo de missão é {reported:.3f} s, mas o valor recalculado é {expected:.3f} s.</translation>
    </message>
    <message>
      <source>The lower bound {lower:.3f} s is above the mission time {mission:.3f} s.</source>
      <translation>O limite inferior de {lower:.3f} s é maior que o tempo de missão de {mission:.3f} s.</translation>
    </message>
    <message>
      <source>{name} flies {times} routes; the fleet has it {count} time(s).</source>
      <translation>{name} voa {times} rotas, mas aparece {count} vez(es) na frota.</translation>
    </message>
    <message>
      <source>UAV {k}: waypoint {index} has ETA {eta:.3f} s, recomputed {expected:.3f} s.</source>
      <translation>VANT {k}: o ponto de passagem {index} tem ETA de {eta:.3f} s, mas o valor recalculado é {expected:.3f} s.</translation>
    </message>
    <message>
      <source>UAV {k}: the route does not start and end at the base.</source>
      <translation>VANT {k}: a rota não começa e termina na base.</translation>
    </message>
    <message>
      <source>UAV {k}: the waypoints of row {row} are not at that row's two ends.</source>
      <translation>VANT {k}: os pontos de passagem da faixa {row} não estão nas duas extremidades dessa faixa.</translation>
    </message>
    <message>
      <source>Row {row} is flown {times} times instead of once.</source>
      <translation>A faixa {row} é percorrida {times} vezes em vez de uma só.</translation>
    </message>
    <message>
      <source>Checking the mission</source>
      <translation>Verificando a missão</translation>
    </message>
    <message>
      <source>Building the plan</source>
      <translation>Montando o plano</translation>
    </message>
    <message>
      <source>Solving the routing problem</source>
      <translation>Resolvendo o problema de roteamento</translation>
    </message>
    <message>
      <source>There are no rows to fly: check the area (INPUT) and the camera settings.</source>
      <translation>Não há faixas a percorrer: verifique a área (INPUT) e as configurações da câmera.</translation>
    </message>
    <message>
      <source>Unknown FORMULATION "{name}": choose strong or paper.</source>
      <translation>FORMULATION desconhecida "{name}": escolha strong ou paper.</translation>
    </message>
    <message>
      <source>Unknown BALANCING "{name}": choose iterative, none, weighted_count or weighted_mean.</source>
      <translation>BALANCING desconhecido "{name}": escolha iterative, none, weighted_count ou weighted_mean.</translation>
    </message>
    <message>
      <source>The rows need at least {need} min of flight in total, but the batteries of the {fleet} UAVs allow {capacity} min together: at least {uavs} UAVs would be needed, and MAX_UAVS is {fleet}. Raise MAX_UAVS or MAX_FLIGHT_TIME, or cover a smaller area.</source>
      <translation>As faixas exigem pelo menos {need} min de voo no total, mas as baterias dos {fleet} VANTs permitem {capacity} min somadas: seriam necessários pelo menos {uavs} VANTs, e MAX_UAVS é {fleet}. Aumente MAX_UAVS ou MAX_FLIGHT_TIME, ou cubra uma área menor.</translation>
    </message>
    <message>
      <source>Internal error: the plan failed its own check ({problems}). Please report this.</source>
      <translation>Erro interno: o plano não passou na sua própria verificação ({problems}). Por favor, relate este problema.</translation>
    </message>
    <message>
      <source>Row {row} needs {need} min of flight (base → row → base), the longest battery allows {battery} min. Raise MAX_FLIGHT_TIME, choose a BASE closer to the area, or a SWEEP_ANGLE that gives shorter rows.</source>
      <translation>A faixa {row} exige {need} min de voo (base → faixa → base), mas a maior autonomia da bateria permite {battery} min. Aumente MAX_FLIGHT_TIME, escolha uma BASE mais próxima da área ou um SWEEP_ANGLE que gere faixas mais curtas.</translation>
    </message>
    <message>
      <source>Best plan {best:.2f} min, proven bound {bound:.2f} min</source>
      <translation>Melhor plano: {best:.2f} min; limite comprovado: {bound:.2f} min</translation>
    </message>
    <message>
      <source>No plan flies every row within the batteries ({battery} min of flight at most): raise MAX_FLIGHT_TIME or MAX_UAVS, or choose a BASE closer to the area.</source>
      <translation>Nenhum plano percorre todas as faixas dentro da autonomia das baterias ({battery} min de voo, no máximo): aumente MAX_FLIGHT_TIME ou MAX_UAVS, ou escolha uma BASE mais próxima da área.</translation>
    </message>
    <message>
      <source>No plan was found within the time limit of {seconds:g} s; raise TIME_LIMIT.</source>
      <translation>Nenhum plano foi encontrado dentro do limite de tempo de {seconds:g} s; aumente TIME_LIMIT.</translation>
    </message>
    <message>
      <source>Solving the routing problem, round {round}</source>
      <translation>Resolvendo o problema de roteamento, rodada {round}</translation>
    </message>
    <message>
      <source>TIME_LIMIT must be more than 0 seconds.</source>
      <translation>TIME_LIMIT deve ser maior que 0 segundos.</translation>
    </message>
    <message>
      <source>MIP_GAP must be from 0 to less than 100 %.</source>
      <translation>MIP_GAP deve ser maior ou igual a 0 e menor que 100 %.</translation>
    </message>
    <message>
      <source>The HiGHS solver is not installed: install the Python package highspy (pip install highspy), or choose the cbc SOLVER.</source>
      <translation>O solver HiGHS não está instalado: instale o pacote Python highspy (pip install highspy) ou escolha o SOLVER cbc.</translation>
    </message>
    <message>
      <source>The CBC solver was not found: install PuLP with its bundled CBC (pip install pulp) or put a cbc program on the PATH, or choose the highs SOLVER.</source>
      <translation>O solver CBC não foi encontrado: instale o PuLP com o CBC que o acompanha (pip install pulp), coloque um programa cbc no PATH ou escolha o SOLVER highs.</translation>
    </message>
    <message>
      <source>Unknown SOLVER "{name}": choose highs or cbc.</source>
      <translation>SOLVER desconhecido "{name}": escolha highs ou cbc.</translation>
    </message>
    <message>
      <source>The {solver} solver failed ({error}); try the other SOLVER.</source>
      <translation>O solver {solver} falhou ({error}); tente o outro SOLVER.</translation>
    </message>
    <message>
      <source>install your distribution's shapely 2 where it has one (Debian 13 and later, Ubuntu 24.04 and later: apt install python3-shapely), or build shapely on the system GEOS: python3 -m pip install --user --no-binary shapely "shapely&gt;=2,&lt;3" (needs the GEOS development files, e.g. libgeos-dev)</source>
      <translation>instale o shapely 2 da sua distribuição, onde houver (Debian 13 ou mais novo, Ubuntu 24.04 ou mais novo: apt install python3-shapely), ou compile o shapely sobre o GEOS do sistema: python3 -m pip install --user --no-binary shapely "shapely&gt;=2,&lt;3" (requer os arquivos de desenvolvimento do GEOS, por exemplo libgeos-dev)</translation>
    </message>
    <message>
      <source>install shapely from the OSGeo4W installer (package python3-shapely) and remove the shapely that pip or qpip installed</source>
      <translation>instale o shapely pelo instalador OSGeo4W (pacote python3-shapely) e remova o shapely que o pip ou o qpip instalou</translation>
    </message>
    <message>
      <source>remove the shapely that pip or qpip installed, so that QGIS uses the one its installer ships</source>
      <translation>remova o shapely que o pip ou o qpip instalou, para que o QGIS use o que vem com o seu instalador</translation>
    </message>
    <message>
      <source>This algorithm needs Python packages that QGIS cannot import: {reasons}. Install them with the qpip plugin (Plugins &gt; Manage and Install Plugins &gt; qpip, then restart QGIS), or in a terminal with the Python that runs QGIS: python3 -m pip install --user {specs}</source>
      <translation>Este algoritmo precisa de pacotes Python que o QGIS não consegue importar: {reasons}. Instale-os com o complemento qpip (Complementos &gt; Gerenciar e Instalar Complementos &gt; qpip; depois reinicie o QGIS) ou, em um terminal, com o Python que executa o QGIS: python3 -m pip install --user {specs}</translation>
    </message>
    <message>
      <source>shapely {shapely_version} ({location}) is built on GEOS {shapely_geos}, but QGIS runs on GEOS {qgis_geos}; two GEOS in one process corrupt geometries. To fix it, {fix}, then restart QGIS.</source>
      <translation>O shapely {shapely_version} ({location}) foi construído sobre o GEOS {shapely_geos}, mas o QGIS usa o GEOS {qgis_geos}; dois GEOS no mesmo processo corrompem geometrias. Para corrigir, {fix} e reinicie o QGIS.</translation>
    </message>
    <message>
      <source>install your distribution's shapely 2 where it has one (Debian 13 and later, Ubuntu 24.04 and later: apt install python3-shapely), or the wheels that bundle GEOS {geos}: python3 -m pip install --user "{spec}"</source>
      <translation>instale o shapely 2 da sua distribuição, onde houver (Debian 13 ou mais novo, Ubuntu 24.04 ou mais novo: apt install python3-shapely), ou os pacotes wheel que trazem o GEOS {geos}: python3 -m pip install --user "{spec}"</translation>
    </message>
    <message>
      <source>{module} {version} is too old; {spec} is needed</source>
      <translation>{module} {version} é antigo demais; é necessário {spec}</translation>
    </message>
    <message>
      <source>{module} is not installed ({reason})</source>
      <translation>{module} não está instalado ({reason})</translation>
    </message>
    <message>
      <source>Compute coverage rows</source>
      <translation>Calcular faixas de cobertura</translation>
    </message>
    <message>
      <source>Lays out the sweep rows a camera UAV flies to cover an area (Avellar et al. 2015, §3.1): footprint L = H·l/f (eq. 1), N_l = ceil(h_min / (L·(1 − s))) rows (eq. 2) spaced d_l = h_min / N_l (eq. 3), row i at i·d_l − d_l/2 across the area (eq. 4), perpendicular to its smallest width unless a row direction is given.</source>
      <translation>Traça as faixas que um VANT com câmera percorre para cobrir uma área (Avellar et al. 2015, §3.1): largura imageada L = H·l/f (eq. 1), N_l = ceil(h_min / (L·(1 − s))) faixas (eq. 2) espaçadas de d_l = h_min / N_l (eq. 3), faixa i em i·d_l − d_l/2 através da área (eq. 4), perpendiculares à menor largura da área, a menos que seja informada uma direção das faixas.</translation>
    </message>
    <message>
      <source>One line per row, in the layer's CRS: row_id, its graph nodes node_a = 2i and node_b = 2i + 1 (§3.1, the base is node 1), the sweep line it lies on, length, spacing and photo count.</source>
      <translation>Uma linha por faixa, no SRC da camada: row_id, seus nós no grafo node_a = 2i e node_b = 2i + 1 (§3.1; a base é o nó 1), a linha de varredura em que ela está, comprimento, espaçamento e número de fotos.</translation>
    </message>
    <message>
      <source>Coverage rows</source>
      <translation>Faixas de cobertura</translation>
    </message>
    <message>
      <source>Number of rows</source>
      <translation>Número de faixas</translation>
    </message>
    <message>
      <source>Row spacing (m)</source>
      <translation>Espaçamento entre faixas (m)</translation>
    </message>
    <message>
      <source>Footprint width across track (m)</source>
      <translation>Largura imageada transversal (m)</translation>
    </message>
    <message>
      <source>Row direction (degrees clockwise from north)</source>
      <translation>Direção das faixas (graus no sentido horário a partir do norte)</translation>
    </message>
    <message>
      <source>Area width across the rows (m)</source>
      <translation>Largura da área transversal às faixas (m)</translation>
    </message>
    <message>
      <source>Ground sample distance (cm/px)</source>
      <translation>Distância de amostragem no solo – GSD (cm/px)</translation>
    </message>
    <message>
      <source>{count} rows spaced {spacing:.2f} m, footprint {footprint:.2f} m, rows heading {heading:.1f}°.</source>
      <translation>{count} faixas espaçadas de {spacing:.2f} m, largura imageada de {footprint:.2f} m, faixas com rumo de {heading:.1f}°.</translation>
    </message>
    <message>
      <source>Export plan to KML (Google Earth)</source>
      <translation>Exportar plano para KML (Google Earth)</translation>
    </message>
    <message>
      <source>Writes a plan as KML, or KMZ when the file name ends in .kmz: one folder per UAV with its route at flight altitude (relative to the ground) and its numbered waypoints, in the UAV's colour, with launch, landing, flight time and battery use; the area outline and the base. Coordinates in WGS84 whatever the layers' CRS.</source>
      <translation>Grava um plano em KML, ou em KMZ quando o nome do arquivo termina em .kmz: uma pasta por VANT com sua rota na altura de voo (relativa ao solo) e seus pontos de passagem numerados, na cor do VANT, com lançamento, pouso, tempo de voo e uso da bateria; além do contorno da área e da base. Coordenadas em WGS84, qualquer que seja o SRC das camadas.</translation>
    </message>
    <message>
      <source>The routes layer of a plan (OUTPUT_ROUTES of 'Plan multi-UAV coverage mission').</source>
      <translation>A camada de rotas de um plano (OUTPUT_ROUTES de 'Planejar missão de cobertura multi-VANT').</translation>
    </message>
    <message>
      <source>The waypoints layer of the same plan (OUTPUT_WAYPOINTS).</source>
      <translation>A camada de pontos de passagem do mesmo plano (OUTPUT_WAYPOINTS).</translation>
    </message>
    <message>
      <source>UAV routes</source>
      <translation>Rotas dos VANTs</translation>
    </message>
    <message>
      <source>Waypoints</source>
      <translation>Pontos de passagem (waypoints)</translation>
    </message>
    <message>
      <source>Optional polygon layer drawn as the survey area's outline.</source>
      <translation>Camada de polígonos opcional, desenhada como contorno da área do levantamento.</translation>
    </message>
    <message>
      <source>Draw a curtain from each route down to the ground, which helps read heights in Google Earth.</source>
      <translation>Desenha uma cortina de cada rota até o solo, o que ajuda a ler as alturas no Google Earth.</translation>
    </message>
    <message>
      <source>Where to write the file; .kmz gives a zipped KML.</source>
      <translation>Onde gravar o arquivo; .kmz gera um KML compactado.</translation>
    </message>
    <message>
      <source>Area outline</source>
      <translation>Contorno da área</translation>
    </message>
    <message>
      <source>Extrude routes to the ground</source>
      <translation>Estender as rotas até o solo</translation>
    </message>
    <message>
      <source>KML file</source>
      <translation>Arquivo KML</translation>
    </message>
    <message>
      <source>KML files (*.kml);;KMZ files (*.kmz)</source>
      <translation>Arquivos KML (*.kml);;Arquivos KMZ (*.kmz)</translation>
    </message>
    <message>
      <source>{count} UAV route(s) written to {path}.</source>
      <translation>{count} rota(s) de VANT gravada(s) em {path}.</translation>
    </message>
    <message>
      <source>Export plan to autopilot mission files</source>
      <translation>Exportar plano para arquivos de missão do piloto automático</translation>
    </message>
    <message>
      <source>Writes one mission per UAV for the ground station: QGroundControl .plan (take-off, a waypoint at each row end, the camera triggering by distance along each row, return to launch) and/or MAVLink .waypoints (QGC WPL 110, read by Mission Planner and QGroundControl). Files are named &lt;layer&gt;_uav&lt;k&gt;.plan / .waypoints.</source>
      <translation>Grava uma missão por VANT para a estação de solo: .plan do QGroundControl (decolagem, um ponto de passagem em cada extremidade de faixa, disparo da câmera por distância ao longo de cada faixa, retorno ao ponto de lançamento) e/ou .waypoints MAVLink (QGC WPL 110, lido pelo Mission Planner e pelo QGroundControl). Os arquivos recebem o nome &lt;layer&gt;_uav&lt;k&gt;.plan / .waypoints.</translation>
    </message>
    <message>
      <source>Which files to write for each UAV.</source>
      <translation>Quais arquivos gravar para cada VANT.</translation>
    </message>
    <message>
      <source>Folder for the files (created when missing); existing files of the same name are replaced.</source>
      <translation>Pasta dos arquivos (criada se não existir); arquivos existentes com o mesmo nome são substituídos.</translation>
    </message>
    <message>
      <source>File format</source>
      <translation>Formato dos arquivos</translation>
    </message>
    <message>
      <source>Output folder</source>
      <translation>Pasta de saída</translation>
    </message>
    <message>
      <source>Files written</source>
      <translation>Arquivos gravados</translation>
    </message>
    <message>
      <source>The routes carry no photo trigger distance (plan with the sensor height to get one): the files have no camera commands.</source>
      <translation>As rotas não trazem distância de disparo da câmera (planeje informando a altura do sensor para obtê-la): os arquivos não terão comandos de câmera.</translation>
    </message>
    <message>
      <source>QGroundControl plan (.plan)</source>
      <translation>Plano do QGroundControl (.plan)</translation>
    </message>
    <message>
      <source>MAVLink waypoints (.waypoints)</source>
      <translation>Pontos de passagem MAVLink (.waypoints)</translation>
    </message>
    <message>
      <source>Both</source>
      <translation>Ambos</translation>
    </message>
    <message>
      <source>Plan multi-UAV coverage mission</source>
      <translation>Planejar missão de cobertura multi-VANT</translation>
    </message>
    <message>
      <source>Plans a minimum-time coverage mission for a team of camera UAVs (Avellar et al. 2015): sweep rows from the camera, altitude and overlap (eqs. 1–4), then the routing MILP of eqs. 5–16 decides how many UAVs to launch and which rows each flies, in which order and direction, given the operators' cumulative setup time t_s·ceil(k/O) and each UAV's battery. Outputs routes at flight altitude, waypoints with times from mission start, and the rows with the UAV that flies them.</source>
      <translation>Planeja uma missão de cobertura de tempo mínimo para uma equipe de VANTs com câmera (Avellar et al. 2015): traça as faixas a partir da câmera, da altura de voo e da sobreposição (eqs. 1–4); em seguida, o MILP de roteamento das eqs. 5–16 decide quantos VANTs lançar e quais faixas cada um percorre, em que ordem e sentido, considerando o tempo de preparação acumulado dos operadores, t_s·ceil(k/O), e a bateria de cada VANT. Gera as rotas na altura de voo, os pontos de passagem com os tempos contados do início da missão e as faixas com o VANT que percorre cada uma.</translation>
    </message>
    <message>
      <source>Where the UAVs take off and land (graph node 1). Pick it on the map or type 'x,y [EPSG:code]'.</source>
      <translation>Onde os VANTs decolam e pousam (nó 1 do grafo). Escolha no mapa ou digite 'x,y [EPSG:code]'.</translation>
    </message>
    <message>
      <source>One 3-D line per launched UAV at flight altitude, base to base: launch order, name, setup, launch, flight and landing minutes from mission start, length, rows and battery use.</source>
      <translation>Uma linha 3D por VANT lançado, na altura de voo, da base à base: ordem de lançamento, nome, minutos de preparação, lançamento, voo e pouso contados do início da missão, comprimento, faixas e uso da bateria.</translation>
    </message>
    <message>
      <source>Every turn point in flight order: UAV, sequence, kind (base, row_start = camera on, row_end = camera off), row, altitude and time from mission start.</source>
      <translation>Cada ponto de curva na ordem de voo: VANT, sequência, tipo (base, row_start = câmera ligada, row_end = câmera desligada), faixa, altura e tempo desde o início da missão.</translation>
    </message>
    <message>
      <source>The coverage rows with the UAV that flies each, its place in that UAV's route and the direction (forward = node_a to node_b).</source>
      <translation>As faixas de cobertura com o VANT que percorre cada uma, sua posição na rota desse VANT e o sentido (forward = de node_a para node_b).</translation>
    </message>
    <message>
      <source>A table, one row per launched UAV: launch order, the operator who prepares it, when setup starts, take-off, landing, flight minutes and battery use (minutes from mission start).</source>
      <translation>Uma tabela, com uma linha por VANT lançado: ordem de lançamento, o operador que o prepara, quando começa a preparação, decolagem, pouso, minutos de voo e uso da bateria (minutos contados do início da missão).</translation>
    </message>
    <message>
      <source>Optional: also write the plan as KML/KMZ, as 'Export plan to KML' does.</source>
      <translation>Opcional: também grava o plano em KML/KMZ, como faz 'Exportar plano para KML'.</translation>
    </message>
    <message>
      <source>Laying out the coverage rows (eqs. 1–4)…</source>
      <translation>Traçando as faixas de cobertura (eqs. 1–4)…</translation>
    </message>
    <message>
      <source>Launch point (base)</source>
      <translation>Ponto de lançamento (base)</translation>
    </message>
    <message>
      <source>Planned rows</source>
      <translation>Faixas planejadas</translation>
    </message>
    <message>
      <source>Launch schedule</source>
      <translation>Cronograma de lançamento</translation>
    </message>
    <message>
      <source>KML for Google Earth</source>
      <translation>KML para o Google Earth</translation>
    </message>
    <message>
      <source>Mission time (min)</source>
      <translation>Tempo de missão (min)</translation>
    </message>
    <message>
      <source>UAVs launched</source>
      <translation>VANTs lançados</translation>
    </message>
    <message>
      <source>Solver status</source>
      <translation>Status do solver</translation>
    </message>
    <message>
      <source>Optimality gap (%)</source>
      <translation>Gap de otimalidade (%)</translation>
    </message>
    <message>
      <source>Proven lower bound on the mission time (min)</source>
      <translation>Limite inferior provado do tempo de missão (min)</translation>
    </message>
    <message>
      <source>{rows} rows; solving the routing problem for up to {uavs} UAVs…</source>
      <translation>{rows} faixas; resolvendo o problema de roteamento para até {uavs} VANTs…</translation>
    </message>
    <message>
      <source>Mission time {minutes:.2f} min with {count} UAV(s); solver status: {status}.</source>
      <translation>Tempo de missão de {minutes:.2f} min com {count} VANT(s); status do solver: {status}.</translation>
    </message>
    <message>
      <source>SOLVER: {solver} is not available here; choose CBC, or install highspy for HiGHS.</source>
      <translation>SOLVER: {solver} não está disponível aqui; escolha CBC ou instale o highspy para usar o HiGHS.</translation>
    </message>
    <message>
      <source>Proven lower bound {bound:.2f} min: the plan is at most {gap:.2f} % above the best possible mission time.</source>
      <translation>Limite inferior comprovado de {bound:.2f} min: o plano está no máximo {gap:.2f} % acima do melhor tempo de missão possível.</translation>
    </message>
    <message>
      <source>UAV {k} ({name}): {rows} rows, take-off {launch:.1f} min, flight {flight:.1f} min, lands {land:.1f} min, battery {battery:.0f} %.</source>
      <translation>VANT {k} ({name}): {rows} faixas, decolagem em {launch:.1f} min, voo de {flight:.1f} min, pouso em {land:.1f} min, bateria {battery:.0f} %.</translation>
    </message>
    <message>
      <source>Canceled by user.</source>
      <translation>Cancelado pelo usuário.</translation>
    </message>
    <message>
      <source>{label} ({name}) must be at least {limit:g}; it is {value:g}.</source>
      <translation>{label} ({name}) deve ser pelo menos {limit:g}; o valor é {value:g}.</translation>
    </message>
    <message>
      <source>{label} ({name}) must be at most {limit:g}; it is {value:g}.</source>
      <translation>{label} ({name}) deve ser no máximo {limit:g}; o valor é {value:g}.</translation>
    </message>
    <message>
      <source>ROUTES has no route: plan a mission first.</source>
      <translation>ROUTES não tem nenhuma rota: planeje uma missão primeiro.</translation>
    </message>
    <message>
      <source>{parameter}: the layer could not be opened.</source>
      <translation>{parameter}: não foi possível abrir a camada.</translation>
    </message>
    <message>
      <source>{parameter} lacks the field(s) {fields}: give the layer that 'Plan multi-UAV coverage mission' wrote.</source>
      <translation>Falta(m) em {parameter} o(s) campo(s) {fields}: informe a camada gravada por 'Planejar missão de cobertura multi-VANT'.</translation>
    </message>
    <message>
      <source>WAYPOINTS has no waypoint of UAV {k}: give the waypoints of the same plan as ROUTES.</source>
      <translation>WAYPOINTS não tem nenhum ponto de passagem do VANT {k}: informe os pontos de passagem do mesmo plano de ROUTES.</translation>
    </message>
    <message>
      <source>How many UAVs can be launched at most. The optimiser chooses how many to use (eqs. 15–16): with few operators, launching more can make the mission longer.</source>
      <translation>Quantos VANTs podem ser lançados, no máximo. O otimizador escolhe quantos usar (eqs. 15–16): com poucos operadores, lançar mais VANTs pode deixar a missão mais longa.</translation>
    </message>
    <message>
      <source>People preparing and launching UAVs at the same time. UAV k takes off after t_s·ceil(k/O) (eq. 7).</source>
      <translation>Pessoas preparando e lançando VANTs ao mesmo tempo. O VANT k decola após t_s·ceil(k/O) (eq. 7).</translation>
    </message>
    <message>
      <source>Minutes one operator needs to prepare and launch one UAV (batteries, GPS fix, launch): t_s.</source>
      <translation>Minutos de que um operador precisa para preparar e lançar um VANT (baterias, fix do GPS, lançamento): t_s.</translation>
    </message>
    <message>
      <source>Flight minutes one battery allows (L_k, eq. 8); setup time is not counted.</source>
      <translation>Minutos de voo que uma bateria permite (L_k, eq. 8); o tempo de preparação não é contado.</translation>
    </message>
    <message>
      <source>Ground speed of every UAV along rows and transits, metres per second.</source>
      <translation>Velocidade em relação ao solo de todos os VANTs, nas faixas e nos deslocamentos, em metros por segundo.</translation>
    </message>
    <message>
      <source>Optional table, one row per UAV in launch order, with columns name, speed_ms and max_flight_min. When given it replaces UAVs available, speed and battery endurance.</source>
      <translation>Tabela opcional, com uma linha por VANT na ordem de lançamento e as colunas name, speed_ms e max_flight_min. Quando informada, substitui VANTs disponíveis, velocidade de voo e autonomia da bateria.</translation>
    </message>
    <message>
      <source>Constraints 13–14: after a row, a UAV goes on to a row end on the same side (or home), never diagonally across the area, so photos are all taken flying along rows.</source>
      <translation>Restrições 13–14: depois de uma faixa, o VANT segue para uma extremidade de faixa do mesmo lado (ou volta à base), nunca atravessa a área na diagonal; assim, todas as fotos são tiradas voando ao longo das faixas.</translation>
    </message>
    <message>
      <source>Iterative fixes the longest route, removes its UAV and rows and solves again for the rest, so no UAV flies useless detours (§3.2). The weighted objectives are the paper's first strategy.</source>
      <translation>O modo Iterativo fixa a rota mais longa, remove o VANT dela e suas faixas e resolve de novo para o restante, de modo que nenhum VANT faça desvios inúteis (§3.2). Os objetivos ponderados são a primeira estratégia do artigo.</translation>
    </message>
    <message>
      <source>Strong starts from a fast constructive plan improved by local search and a lower bound from the setup and work structure, then lists every set of rows a UAV could fly in a better plan, each with its quickest tour, and picks one set per UAV: that proves the optimum. When the sets are too many it re-solves the latest UAV's rows with its neighbours', searches on, and solves a model where each row is one cluster with a direction choice; on the largest surveys the local search takes all the time left. It never returns a plan worse than its fast one. Paper solves the routing model exactly as Avellar et al. write it, which proves only small missions.</source>
      <translation>O modo Forte parte de um plano construtivo rápido, melhorado por busca local, e de um limite inferior a partir da estrutura de preparação e de trabalho; em seguida lista todo conjunto de faixas que um VANT poderia voar num plano melhor, cada um com seu percurso mais rápido, e escolhe um conjunto por VANT: isso comprova o ótimo. Quando os conjuntos são numerosos demais, ele resolve de novo as faixas do VANT que pousa por último junto com as dos vizinhos, continua a busca e resolve um modelo em que cada faixa é um cluster com escolha de sentido; nos levantamentos maiores, a busca local usa todo o tempo restante. Ele nunca retorna um plano pior que o seu plano rápido. O modo Artigo resolve o modelo de roteamento exatamente como Avellar et al. o escrevem, o que só comprova a otimalidade de missões pequenas.</translation>
    </message>
    <message>
      <source>HiGHS (highspy) runs inside QGIS; CBC is the solver bundled with PuLP.</source>
      <translation>O HiGHS (highspy) roda dentro do QGIS; o CBC é o solver que acompanha o PuLP.</translation>
    </message>
    <message>
      <source>Seconds for the whole optimisation. A plan stopped by the limit is the best one found, reported with its status and gap, never called optimal.</source>
      <translation>Segundos para toda a otimização. Um plano interrompido pelo limite é o melhor encontrado, informado com seu status e gap, e nunca é chamado de ótimo.</translation>
    </message>
    <message>
      <source>Stop when the plan is proven within this percentage of the best possible mission time.</source>
      <translation>Parar quando for comprovado que o plano está dentro desta porcentagem do melhor tempo de missão possível.</translation>
    </message>
    <message>
      <source>UAVs available (M)</source>
      <translation>VANTs disponíveis (M)</translation>
    </message>
    <message>
      <source>Operators (O)</source>
      <translation>Operadores (O)</translation>
    </message>
    <message>
      <source>Setup time per UAV (min)</source>
      <translation>Tempo de preparação por VANT (min)</translation>
    </message>
    <message>
      <source>Battery endurance (min)</source>
      <translation>Autonomia da bateria (min)</translation>
    </message>
    <message>
      <source>Flight speed (m/s)</source>
      <translation>Velocidade de voo (m/s)</translation>
    </message>
    <message>
      <source>Fleet table</source>
      <translation>Tabela da frota</translation>
    </message>
    <message>
      <source>Avoid crossing the area between rows</source>
      <translation>Evitar cruzar a área entre faixas</translation>
    </message>
    <message>
      <source>Route balancing</source>
      <translation>Balanceamento das rotas</translation>
    </message>
    <message>
      <source>MILP formulation</source>
      <translation>Formulação MILP</translation>
    </message>
    <message>
      <source>MILP solver</source>
      <translation>Solver MILP</translation>
    </message>
    <message>
      <source>Solver time limit (s)</source>
      <translation>Tempo limite do solver (s)</translation>
    </message>
    <message>
      <source>Accepted optimality gap (%)</source>
      <translation>Gap de otimalidade aceito (%)</translation>
    </message>
    <message>
      <source>FLEET is empty: give one row per UAV, or leave it out to use UAVs available, speed and battery endurance.</source>
      <translation>FLEET está vazia: informe uma linha por VANT ou deixe-a de fora para usar VANTs disponíveis, velocidade de voo e autonomia da bateria.</translation>
    </message>
    <message>
      <source>Iterative: every UAV's route optimal (the paper's second strategy)</source>
      <translation>Iterativo: rota de cada VANT ótima (segunda estratégia do artigo)</translation>
    </message>
    <message>
      <source>None: only the longest route is optimised</source>
      <translation>Nenhum: só a rota mais longa é otimizada</translation>
    </message>
    <message>
      <source>Weighted: mission time + ρ·(UAVs used)</source>
      <translation>Ponderado: tempo de missão + ρ·(VANTs usados)</translation>
    </message>
    <message>
      <source>Weighted: mission time + ρ·(mean UAV time)</source>
      <translation>Ponderado: tempo de missão + ρ·(tempo médio por VANT)</translation>
    </message>
    <message>
      <source>Strong: fast plan, exact set partitioning, proven bounds (default)</source>
      <translation>Forte: plano rápido, particionamento exato em conjuntos, limites comprovados (padrão)</translation>
    </message>
    <message>
      <source>Paper: eqs. 5–16 exactly as published</source>
      <translation>Artigo: eqs. 5–16 exatamente como publicadas</translation>
    </message>
    <message>
      <source>FLEET lacks the column(s) {columns}; it needs name, speed_ms and max_flight_min.</source>
      <translation>Falta(m) em FLEET a(s) coluna(s) {columns}; são necessárias name, speed_ms e max_flight_min.</translation>
    </message>
    <message>
      <source>FLEET row {row}: speed_ms and max_flight_min must be numbers.</source>
      <translation>Linha {row} de FLEET: speed_ms e max_flight_min devem ser números.</translation>
    </message>
    <message>
      <source>{name} must be one of {names} (or its number, 0 to {last}); it is "{value}".</source>
      <translation>{name} deve ser um de {names} (ou o seu número, de 0 a {last}); é "{value}".</translation>
    </message>
    <message>
      <source>Scripts may give the name instead of the number: {names}.</source>
      <translation>Scripts podem dar o nome em vez do número: {names}.</translation>
    </message>
    <message>
      <source>UAV Coverage Planner</source>
      <translation>UAV Coverage Planner</translation>
    </message>
    <message>
      <source>UAV Coverage Planner {version}</source>
      <translation>UAV Coverage Planner {version}</translation>
    </message>
    <message>
      <source>{parameter} has no features (or none selected while 'Selected features only' is on). Give a layer with at least one polygon.</source>
      <translation>{parameter} não tem feições (ou nenhuma está selecionada com 'Apenas feições selecionadas' ativado). Informe uma camada com pelo menos um polígono.</translation>
    </message>
    <message>
      <source>Exact area (split rows at concavities and holes)</source>
      <translation>Área exata (divide as faixas em concavidades e buracos)</translation>
    </message>
    <message>
      <source>Convex hull (the paper)</source>
      <translation>Envoltória convexa (como no artigo)</translation>
    </message>
    <message>
      <source>Polygon layer of the area. Several polygons, multi-part polygons and holes are covered together in one plan. Any CRS: the geometry is worked in a local metric CRS (the layer's own when it is projected in metres with under 1 % scale error there, else the UTM zone of the area's centre) and written back in the layer's CRS.</source>
      <translation>Camada de polígonos da área. Vários polígonos, polígonos multipartes e buracos são cobertos juntos em um único plano. Qualquer SRC: a geometria é processada em um SRC métrico local (o da própria camada, quando ela é projetada em metros com erro de escala inferior a 1 % na área; caso contrário, o fuso UTM do centro da área) e gravada de volta no SRC da camada.</translation>
    </message>
    <message>
      <source>Width l of the camera's image sensor across the flight direction, in millimetres (eq. 1).</source>
      <translation>Largura l do sensor de imagem da câmera, transversal à direção de voo, em milímetros (eq. 1).</translation>
    </message>
    <message>
      <source>Focal length f of the lens, in millimetres (the real one, not the 35 mm equivalent).</source>
      <translation>Distância focal f da lente, em milímetros (a real, não a equivalente em 35 mm).</translation>
    </message>
    <message>
      <source>Flying height H above the ground, in metres. The footprint across track is L = H·l/f (eq. 1).</source>
      <translation>Altura de voo H acima do solo, em metros. A largura imageada transversal é L = H·l/f (eq. 1).</translation>
    </message>
    <message>
      <source>Overlap s between the images of neighbouring rows, in percent, from 0 to less than 100 (eq. 2: rows are at most L·(1 − s) apart).</source>
      <translation>Sobreposição s entre as imagens de faixas vizinhas, em porcentagem, de 0 a menos de 100 (eq. 2: as faixas ficam a no máximo L·(1 − s) umas das outras).</translation>
    </message>
    <message>
      <source>Direction the rows are flown, in degrees clockwise from grid north. Leave empty for the automatic choice: rows perpendicular to the area's smallest width, the fewest rows and turns (§3.1). Set it to fly into the wind or along crop rows.</source>
      <translation>Direção em que as faixas são percorridas, em graus no sentido horário a partir do norte da quadrícula. Deixe vazio para a escolha automática: faixas perpendiculares à menor largura da área, com o menor número de faixas e de curvas (§3.1). Defina-a para voar contra o vento ou ao longo das linhas de plantio.</translation>
    </message>
    <message>
      <source>Exact: each sweep line is clipped to the real area, so concave areas and holes give split rows that never leave the area. Convex hull: the paper's method, a non-convex area is flown as its hull.</source>
      <translation>Exata: cada linha de varredura é recortada pela área real, de modo que áreas côncavas e buracos geram faixas divididas que nunca saem da área. Envoltória convexa: o método do artigo; uma área não convexa é voada como sua envoltória.</translation>
    </message>
    <message>
      <source>Height of the image sensor along the flight direction, in millimetres. With it the plan knows the along-track footprint, the photo spacing and the photo count.</source>
      <translation>Altura do sensor de imagem ao longo da direção de voo, em milímetros. Com ela, o plano conhece o comprimento imageado longitudinal, o espaçamento entre fotos e o número de fotos.</translation>
    </message>
    <message>
      <source>Image width in pixels across track; with it the ground sample distance (GSD) is reported.</source>
      <translation>Largura da imagem em pixels, transversal à direção de voo; com ela, a distância de amostragem no solo (GSD) é informada.</translation>
    </message>
    <message>
      <source>Overlap between consecutive photos along a row, in percent; sets the camera trigger distance (along-track footprint × (1 − front overlap)) when the sensor height is known.</source>
      <translation>Sobreposição entre fotos consecutivas ao longo de uma faixa, em porcentagem; define a distância de disparo da câmera (comprimento imageado longitudinal × (1 − sobreposição frontal)) quando a altura do sensor é conhecida.</translation>
    </message>
    <message>
      <source>Safety limit: an area, altitude and overlap that would make more rows than this stop with a message instead of planning for hours.</source>
      <translation>Limite de segurança: uma área, altura de voo e sobreposição que gerariam mais faixas do que isto param com uma mensagem, em vez de ficar planejando por horas.</translation>
    </message>
    <message>
      <source>Area to cover</source>
      <translation>Área a cobrir</translation>
    </message>
    <message>
      <source>Sensor width (mm)</source>
      <translation>Largura do sensor (mm)</translation>
    </message>
    <message>
      <source>Focal length (mm)</source>
      <translation>Distância focal (mm)</translation>
    </message>
    <message>
      <source>Flight altitude above ground (m)</source>
      <translation>Altura de voo acima do solo (m)</translation>
    </message>
    <message>
      <source>Side overlap (%)</source>
      <translation>Sobreposição lateral (%)</translation>
    </message>
    <message>
      <source>Area mode</source>
      <translation>Modo da área</translation>
    </message>
    <message>
      <source>Sensor height (mm)</source>
      <translation>Altura do sensor (mm)</translation>
    </message>
    <message>
      <source>Image width (px)</source>
      <translation>Largura da imagem (px)</translation>
    </message>
    <message>
      <source>Front overlap (%)</source>
      <translation>Sobreposição frontal (%)</translation>
    </message>
    <message>
      <source>Maximum number of rows</source>
      <translation>Número máximo de faixas</translation>
    </message>
  </context>
</TS>