<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU">
<context>
    <name>AcquisitionTab</name>
    <message>
        <source>Summing {0} samples…</source>
        <extracomment>The span the readout describes changed (seconds; None: nothing shown).</extracomment>
        <translation>Суммирование {0} отсчётов…</translation>
    </message>
    <message>
        <source>restart</source>
        <translation>перезапуск</translation>
    </message>
    <message>
        <source>gap: {0} lost</source>
        <translation>пропуск: потеряно {0}</translation>
    </message>
</context>
<context>
    <name>AllanView</name>
    <message>
        <source>Allan deviation (overlapping)</source>
        <translation>Девиация Аллана (с перекрытием)</translation>
    </message>
    <message>
        <source>τ, s</source>
        <translation>τ, с</translation>
    </message>
    <message>
        <source>σ(τ), V</source>
        <translation>σ(τ), В</translation>
    </message>
    <message>
        <source>confidence interval</source>
        <translation>доверительный интервал</translation>
    </message>
    <message>
        <source>σ(τ)</source>
        <translation>σ(τ)</translation>
    </message>
    <message>
        <source>Noise terms read off (IEEE 952)</source>
        <translation>Составляющие шума (IEEE 952)</translation>
    </message>
    <message>
        <source>Allan deviation values</source>
        <translation>Значения девиации Аллана</translation>
    </message>
    <message>
        <source>No Allan deviation in this result (it was not asked for).</source>
        <translation>В этом результате нет девиации Аллана (её не запрашивали).</translation>
    </message>
    <message>
        <source>{0} % confidence interval</source>
        <translation>Доверительный интервал {0} %</translation>
    </message>
    <message>
        <source>{0} of {1} samples in {2} gap-free run(s) (no difference spans a gap); {3} τ; intervals from the equivalent degrees of freedom of NIST SP 1065 for the noise type found at each τ.</source>
        <translation>{0} из {1} отсчётов в {2} участках без пропусков (ни одна разность не проходит через пропуск); {3} τ; интервалы — по эквивалентным степеням свободы NIST SP 1065 для типа шума, найденного при каждом τ.</translation>
    </message>
    <message>
        <source>octave</source>
        <translation>октавные</translation>
    </message>
    <message>
        <source>dense</source>
        <translation>плотные</translation>
    </message>
    <message>
        <source>quantisation Q</source>
        <translation>квантование Q</translation>
    </message>
    <message>
        <source>velocity random walk N</source>
        <translation>случайное блуждание скорости N</translation>
    </message>
    <message>
        <source>bias instability B</source>
        <translation>нестабильность смещения B</translation>
    </message>
    <message>
        <source>acceleration random walk K</source>
        <translation>случайное блуждание ускорения K</translation>
    </message>
    <message>
        <source>quantisation noise</source>
        <translation>шум квантования</translation>
    </message>
    <message>
        <source>velocity random walk</source>
        <translation>случайное блуждание скорости</translation>
    </message>
    <message>
        <source>bias instability</source>
        <translation>нестабильность смещения</translation>
    </message>
    <message>
        <source>acceleration random walk</source>
        <translation>случайное блуждание ускорения</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Составляющая</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значение</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Единица</translation>
    </message>
    <message>
        <source>in {0}</source>
        <translation>в {0}</translation>
    </message>
    <message>
        <source>Slope</source>
        <translation>Наклон</translation>
    </message>
    <message>
        <source>Read at τ, s</source>
        <translation>Снято при τ, с</translation>
    </message>
    <message>
        <source>From τ, s</source>
        <translation>От τ, с</translation>
    </message>
    <message>
        <source>To τ, s</source>
        <translation>До τ, с</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Точек</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>σ, V</source>
        <translation>σ, В</translation>
    </message>
    <message>
        <source>low, V</source>
        <translation>нижняя, В</translation>
    </message>
    <message>
        <source>high, V</source>
        <translation>верхняя, В</translation>
    </message>
    <message>
        <source>EDF</source>
        <translation>ЭЧСС</translation>
    </message>
    <message>
        <source>noise α</source>
        <translation>шум α</translation>
    </message>
    <message>
        <source>differences</source>
        <translation>разностей</translation>
    </message>
</context>
<context>
    <name>AxesDialog</name>
    <message>
        <source>Axes</source>
        <translation>Оси</translation>
    </message>
    <message>
        <source>All data</source>
        <translation>Все данные</translation>
    </message>
    <message>
        <source>Follow the latest</source>
        <translation>Следить за последними</translation>
    </message>
    <message>
        <source>Fixed, from</source>
        <translation>Фиксированная, от</translation>
    </message>
    <message>
        <source>Scale automatically</source>
        <translation>Масштабировать автоматически</translation>
    </message>
    <message>
        <source>Time axis</source>
        <translation>Ось времени</translation>
    </message>
    <message>
        <source>s</source>
        <translation>с</translation>
    </message>
    <message>
        <source>to</source>
        <translation>до</translation>
    </message>
    <message>
        <source>Value axis</source>
        <translation>Ось значений</translation>
    </message>
    <message>
        <source>From</source>
        <translation>От</translation>
    </message>
    <message>
        <source>V</source>
        <translation>В</translation>
    </message>
    <message>
        <source>{0}: “{1}” is not a number.</source>
        <translation>{0}: «{1}» — не число.</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Следить</translation>
    </message>
    <message>
        <source>The time window must be longer than 0 s.</source>
        <translation>Окно времени должно быть длиннее 0 с.</translation>
    </message>
    <message>
        <source>Time from</source>
        <translation>Время от</translation>
    </message>
    <message>
        <source>Time to</source>
        <translation>Время до</translation>
    </message>
    <message>
        <source>The time axis must end after it begins.</source>
        <translation>Ось времени должна заканчиваться после начала.</translation>
    </message>
    <message>
        <source>Value from</source>
        <translation>Значение от</translation>
    </message>
    <message>
        <source>Value to</source>
        <translation>Значение до</translation>
    </message>
    <message>
        <source>The value axis must end above where it begins.</source>
        <translation>Ось значений должна заканчиваться выше своего начала.</translation>
    </message>
</context>
<context>
    <name>BandwidthFigure</name>
    <message>
        <source>Dashed: the ratio 1/√2 and the required frequency; solid: the −3 dB frequency found.</source>
        <translation>Штриховые: отношение 1/√2 и требуемая частота; сплошная: найденная частота −3 дБ.</translation>
    </message>
    <message>
        <source>Amplitude against frequency</source>
        <translation>Амплитуда в зависимости от частоты</translation>
    </message>
    <message>
        <source>Frequency, Hz</source>
        <translation>Частота, Гц</translation>
    </message>
    <message>
        <source>Ratio to the reference</source>
        <translation>Отношение к опорной</translation>
    </message>
</context>
<context>
    <name>BandwidthPage</name>
    <message>
        <source>Record at each generator frequency</source>
        <translation>Записать на каждой частоте генератора</translation>
    </message>
    <message>
        <source>The session&apos;s recordings</source>
        <translation>Записи сеанса</translation>
    </message>
    <message>
        <source>A CSV of f_Hz, amplitude_V</source>
        <translation>CSV с f_Hz, amplitude_V</translation>
    </message>
    <message>
        <source>Generator frequencies in Hz, in the order they are set</source>
        <translation>Частоты генератора в Гц, в порядке установки</translation>
    </message>
    <message>
        <source>The simulator&apos;s generator; on the bench, set it on the generator</source>
        <translation>Генератор симулятора; на стенде установите частоту на генераторе</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Пуск</translation>
    </message>
    <message>
        <source>Frequencies (Hz):</source>
        <translation>Частоты (Гц):</translation>
    </message>
    <message>
        <source>Amplitude:</source>
        <translation>Амплитуда:</translation>
    </message>
    <message>
        <source>Length at each frequency:</source>
        <translation>Длительность на каждой частоте:</translation>
    </message>
    <message>
        <source>Fit the sines</source>
        <translation>Аппроксимировать синусоиды</translation>
    </message>
    <message>
        <source>Recordings that say their generator frequency: a generator event, f_Hz=… in the notes, or a name such as “50 Hz”.</source>
        <translation>Записи, в которых указана частота генератора: событие генератора, f_Hz=… в примечаниях или имя вида «50 Гц».</translation>
    </message>
    <message>
        <source>Open a CSV of f_Hz, amplitude_V…</source>
        <translation>Открыть CSV с f_Hz, amplitude_V…</translation>
    </message>
    <message>
        <source>Left out after the generator changes inside a recording</source>
        <translation>Отбрасывается после смены частоты генератора внутри записи</translation>
    </message>
    <message>
        <source>Amplitudes</source>
        <translation>Амплитуды</translation>
    </message>
    <message>
        <source>From:</source>
        <translation>Источник:</translation>
    </message>
    <message>
        <source>Channel:</source>
        <translation>Канал:</translation>
    </message>
    <message>
        <source>Settle after a change:</source>
        <translation>Установление после смены:</translation>
    </message>
    <message>
        <source>Reference:</source>
        <translation>Опорная:</translation>
    </message>
    <message>
        <source>Required −3 dB:</source>
        <translation>Требуемая −3 дБ:</translation>
    </message>
    <message>
        <source>Nothing to set: start the check.</source>
        <translation>Нечего устанавливать: начните проверку.</translation>
    </message>
    <message>
        <source>Save picture…</source>
        <translation>Сохранить изображение…</translation>
    </message>
    <message>
        <source>Export table…</source>
        <translation>Экспортировать таблицу…</translation>
    </message>
    <message>
        <source>Kept:</source>
        <translation>Сохранено:</translation>
    </message>
    <message>
        <source>No frequency check yet.</source>
        <translation>Частотной проверки ещё нет.</translation>
    </message>
    <message>
        <source>Give at least two frequencies in Hz, separated by commas: “20, 50, 100”.</source>
        <translation>Задайте не менее двух частот в Гц через запятую: «20, 50, 100».</translation>
    </message>
    <message>
        <source>Sample rate {0:g} S/s (Settings: Step and Points).</source>
        <translation>Частота дискретизации {0:g} отсч./с (Параметры: Шаг и Точки).</translation>
    </message>
    <message>
        <source>It cannot show {0:g} Hz: raise it above {1:g} S/s.</source>
        <translation>Она не может показать {0:g} Гц: поднимите её выше {1:g} отсч./с.</translation>
    </message>
    <message>
        <source>A recording is going on: stop it before starting the check.</source>
        <translation>Идёт запись: остановите её, прежде чем начать проверку.</translation>
    </message>
    <message>
        <source>Frequency {0} of {1}</source>
        <translation>Частота {0} из {1}</translation>
    </message>
    <message>
        <source>Set the generator to this frequency, then press Enter.</source>
        <translation>Установите генератор на эту частоту, затем нажмите Enter.</translation>
    </message>
    <message>
        <source>The simulator&apos;s generator is set by the program.</source>
        <translation>Генератор симулятора устанавливает программа.</translation>
    </message>
    <message>
        <source>f = {0:g} Hz</source>
        <translation>f = {0:g} Гц</translation>
    </message>
    <message>
        <source>Recording {0:g} s…</source>
        <translation>Запись {0:g} с…</translation>
    </message>
    <message>
        <source>Every frequency is recorded.</source>
        <translation>Все частоты записаны.</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Готово</translation>
    </message>
    <message>
        <source>Check stopped ({0}).</source>
        <translation>Проверка остановлена ({0}).</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>остановлено</translation>
    </message>
    <message>
        <source>Fitting the sines…</source>
        <translation>Аппроксимация синусоид…</translation>
    </message>
    <message>
        <source>−3 dB at {0:.1f} Hz: {1} (required ≥ {2:g} Hz)</source>
        <translation>−3 дБ на {0:.1f} Гц: {1} (требуется ≥ {2:g} Гц)</translation>
    </message>
    <message>
        <source>Above {0:g} Hz, the highest measured: {1} (required ≥ {2:g} Hz)</source>
        <translation>Выше {0:g} Гц, наибольшей измеренной: {1} (требуется ≥ {2:g} Гц)</translation>
    </message>
    <message>
        <source>f, Hz</source>
        <translation>f, Гц</translation>
    </message>
    <message>
        <source>fitted f, Hz</source>
        <translation>аппроксимированная f, Гц</translation>
    </message>
    <message>
        <source>amplitude, V</source>
        <translation>амплитуда, В</translation>
    </message>
    <message>
        <source>ratio</source>
        <translation>отношение</translation>
    </message>
    <message>
        <source>phase, °</source>
        <translation>фаза, °</translation>
    </message>
    <message>
        <source>source</source>
        <translation>источник</translation>
    </message>
    <message>
        <source>Frequency check — {0:%Y-%m-%d %H:%M}</source>
        <translation>Частотная проверка — {0:%Y-%m-%d %H:%M}</translation>
    </message>
    <message>
        <source>Kept in the session as “{0}”.</source>
        <translation>Сохранено в сеансе как «{0}».</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Сохранить изображение</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Экспортировать таблицу</translation>
    </message>
</context>
<context>
    <name>Calibration</name>
    <message>
        <source>This calibration leaves the bias Δa undetermined, so it gives no offset to apply; calibrate with positions at two tilts h.</source>
        <translation>Эта калибровка не определяет смещение Δa, поэтому не даёт поправки нуля; калибруйте с положениями при двух наклонах h.</translation>
    </message>
    <message>
        <source>The scale factor is zero or not a number.</source>
        <translation>Масштабный коэффициент равен нулю или не является числом.</translation>
    </message>
    <message>
        <source>{f:g} Hz cannot be measured at {rate:g} samples/s: the frequency must be below half the sample rate.</source>
        <translation>{f:g} Гц нельзя измерить при {rate:g} отсч./с: частота должна быть ниже половины частоты дискретизации.</translation>
    </message>
    <message>
        <source>The recording at {f:g} Hz holds fewer than {cycles} cycles of the sine.</source>
        <translation>Запись на {f:g} Гц содержит меньше {cycles} периодов синусоиды.</translation>
    </message>
    <message>
        <source>The frequency check needs amplitudes at two frequencies at least (got {n}).</source>
        <translation>Частотной проверке нужны амплитуды не менее чем на двух частотах (получено {n}).</translation>
    </message>
    <message>
        <source>Two recordings are at the same frequency; keep one of them.</source>
        <translation>Две записи имеют одинаковую частоту; оставьте одну из них.</translation>
    </message>
    <message>
        <source>Frequencies and amplitudes must be positive numbers.</source>
        <translation>Частоты и амплитуды должны быть положительными числами.</translation>
    </message>
    <message>
        <source>No amplitude at {ref:g} Hz: ratios are to the lowest frequency, {low:g} Hz.</source>
        <translation>Нет амплитуды на {ref:g} Гц: отношения взяты к наименьшей частоте, {low:g} Гц.</translation>
    </message>
    <message>
        <source>The amplitude did not fall by 3 dB up to {high:g} Hz: the −3 dB frequency is higher.</source>
        <translation>Амплитуда не упала на 3 дБ до {high:g} Гц: частота −3 дБ выше.</translation>
    </message>
    <message>
        <source>Position {number} has no readings.</source>
        <extracomment>(h, δ) of positions 1–4</extracomment>
        <translation>Положение {number} не имеет отсчётов.</translation>
    </message>
    <message>
        <source>A reading is not a finite number.</source>
        <translation>Отсчёт не является конечным числом.</translation>
    </message>
    <message>
        <source>Positions 1 and 2 read the same: the scale factor is zero.</source>
        <translation>Положения 1 и 2 дают одинаковые отсчёты: масштабный коэффициент равен нулю.</translation>
    </message>
    <message>
        <source>Positions {positions} have a single reading: no spread, so no uncertainties.</source>
        <translation>Положения {positions} имеют по одному отсчёту: разброса нет, поэтому нет и неопределённостей.</translation>
    </message>
    <message>
        <source>U1 is below U2: the sensor reads −g with its axis up (mounted or wired the other way round); Ku is negative.</source>
        <translation>U1 меньше U2: датчик показывает −g осью чувствительности вверх (установлен или подключён наоборот); Ku отрицателен.</translation>
    </message>
    <message>
        <source>The Fourier reduction needs a full turn in equal steps: {n} positions should be {step:g}° apart.</source>
        <translation>Фурье-обработке нужен полный оборот равными шагами: {n} положений должны быть через {step:g}°.</translation>
    </message>
    <message>
        <source>The Fourier reduction needs at least {needed} positions of a full turn (got {n}).</source>
        <translation>Фурье-обработке нужно не менее {needed} положений полного оборота (получено {n}).</translation>
    </message>
    <message>
        <source>At h = 90° turning the table does not change the input.</source>
        <translation>При h = 90° поворот стола не меняет входного воздействия.</translation>
    </message>
    <message>
        <source>The output does not follow the turn: K1 is zero.</source>
        <translation>Выход не следует за поворотом: K1 равен нулю.</translation>
    </message>
    <message>
        <source>At h = {h:g}° the constant input sin h on the y axis adds its own terms to the DC coefficient (and Kzy·sin h to the first harmonic).</source>
        <translation>При h = {h:g}° постоянное входное воздействие sin h по оси y добавляет свои члены к постоянному коэффициенту (и Kzy·sin h к первой гармонике).</translation>
    </message>
    <message>
        <source>One turn gives K0 + (K2 + Kxx)·c²/2 and K2 − Kxx, not K0, K2 and Kxx apart.</source>
        <translation>Один оборот даёт K0 + (K2 + Kxx)·c²/2 и K2 − Kxx, а не K0, K2 и Kxx по отдельности.</translation>
    </message>
    <message>
        <source>Least squares needs positions, each with h, δ and a reading.</source>
        <translation>Методу наименьших квадратов нужны положения, каждое с h, δ и отсчётом.</translation>
    </message>
    <message>
        <source>The nominal scale factor must be a non-zero number.</source>
        <translation>Номинальный масштабный коэффициент должен быть ненулевым числом.</translation>
    </message>
    <message>
        <source>These positions do not determine the scale factor K (cos δ cos h does not vary independently of the other columns); no parameter can be given.</source>
        <translation>Эти положения не определяют масштабный коэффициент K (cos δ cos h не меняется независимо от других столбцов); ни один параметр не может быть дан.</translation>
    </message>
    <message>
        <source>The residuals scatter {ratio:.1f} times more than the readings do: the model misses something (angle errors, terms not modelled, a disturbed position).</source>
        <translation>Остатки разбросаны в {ratio:.1f} раза больше, чем отсчёты: модель что-то упускает (погрешности углов, неучтённые члены, нарушенное положение).</translation>
    </message>
    <message>
        <source>Uncertainties come from the readings&apos; spread, as no position is to spare.</source>
        <translation>Неопределённости взяты из разброса отсчётов, так как лишних положений нет.</translation>
    </message>
    <message>
        <source>Positions at (h, δ) = {positions} stand out from the fit (externally studentized residual beyond the 5 % Bonferroni limit): measure them again.</source>
        <translation>Положения (h, δ) = {positions} выпадают из аппроксимации (внешне стьюдентизированный остаток за границей Бонферрони 5 %): измерьте их снова.</translation>
    </message>
    <message>
        <source>Unknown model term {term} (known: {known}).</source>
        <extracomment>IEEE Std 1293 terms in the table&apos;s axes (input z, cross axes x and y), as functions of (a_z, a_x, a_y)</extracomment>
        <translation>Неизвестный член модели {term} (известны: {known}).</translation>
    </message>
    <message>
        <source>The manual&apos;s first two columns are identical (cos δ cos h): Kz and Kz·δM enter only as K = Kz(1 + δM); no plan can determine them apart, only K.</source>
        <translation>Первые два столбца методички одинаковы (cos δ cos h): Kz и Kz·δM входят только как K = Kz(1 + δM); никакой план не определит их по отдельности, только K.</translation>
    </message>
    <message>
        <source>δM is given against the nominal scale factor: δM = K/Kz_nom − 1.</source>
        <translation>δM задан относительно номинального масштабного коэффициента: δM = K/Kz_nom − 1.</translation>
    </message>
    <message>
        <source>δM needs a nominal (passport) scale factor to compare K with; none was given.</source>
        <translation>Для δM нужен номинальный (паспортный) масштабный коэффициент, с которым сравнить K; он не задан.</translation>
    </message>
    <message>
        <source>All positions are at h = 0°, where the −sin h column is zero: μ34 does not affect any reading and stays undetermined (Δa is determined). Add positions at a second tilt h.</source>
        <translation>Все положения при h = 0°, где столбец −sin h нулевой: μ34 не влияет ни на один отсчёт и остаётся неопределённым (Δa определено). Добавьте положения при втором наклоне h.</translation>
    </message>
    <message>
        <source>All positions are at one tilt h = {h:g}°: the constant and −sin h columns are proportional, so Δa and μ34 are confounded (only Δa − μ34·sin h is determined). Add positions at a second tilt h.</source>
        <translation>Все положения при одном наклоне h = {h:g}°: столбцы постоянной и −sin h пропорциональны, поэтому Δa и μ34 смешаны (определено только Δa − μ34·sin h). Добавьте положения при втором наклоне h.</translation>
    </message>
    <message>
        <source>{parameter} does not affect any reading at these positions.</source>
        <translation>{parameter} не влияет ни на один отсчёт в этих положениях.</translation>
    </message>
    <message>
        <source>{parameters} cannot be told apart by these positions: they enter only together.</source>
        <translation>{parameters} не различить по этим положениям: они входят только вместе.</translation>
    </message>
    <message>
        <source>K is not determined, so neither are Δa, μ33, μ34 and the other terms, which are ratios to it.</source>
        <translation>K не определён, значит, не определены и Δa, μ33, μ34 и другие члены, являющиеся отношениями к нему.</translation>
    </message>
    <message>
        <source>No position to spare (positions {n} ≤ rank {rank}): the fit passes through every reading and cannot check itself; add positions.</source>
        <translation>Лишних положений нет (положений {n} ≤ ранга {rank}): аппроксимация проходит через каждый отсчёт и не может себя проверить; добавьте положения.</translation>
    </message>
    <message>
        <source>A plan needs positions, each with its h and δ.</source>
        <translation>Плану нужны положения, каждое с h и δ.</translation>
    </message>
    <message>
        <source>a_z² + a_x² + a_y² = 1 at every position: K2, Kxx, Kyy and Δa can never all be separated; leave one of the three terms out.</source>
        <translation>a_z² + a_x² + a_y² = 1 в каждом положении: K2, Kxx, Kyy и Δa никогда не разделить все; исключите один из трёх членов.</translation>
    </message>
    <message>
        <source>The plan is ill-conditioned (condition number {cond:.3g}): the positions barely separate some parameters, whose uncertainties will be large.</source>
        <translation>План плохо обусловлен (число обусловленности {cond:.3g}): положения едва разделяют некоторые параметры, их неопределённости будут большими.</translation>
    </message>
    <message>
        <source>The step must divide {span:g}° into whole steps (got {step:g}°).</source>
        <translation>Шаг должен делить {span:g}° на целое число шагов (получено {step:g}°).</translation>
    </message>
    <message>
        <source>A full turn needs at least {needed} steps (got {n}).</source>
        <translation>Полному обороту нужно не менее {needed} шагов (получено {n}).</translation>
    </message>
    <message>
        <source>The static characteristic needs at least 3 positions (got {n}).</source>
        <translation>Статической характеристике нужно не менее 3 положений (получено {n}).</translation>
    </message>
    <message>
        <source>All positions give the same input ({input:g} g): no characteristic to fit.</source>
        <translation>Все положения дают одинаковое входное воздействие ({input:g} g): нет характеристики для аппроксимации.</translation>
    </message>
    <message>
        <source>Only {distinct} distinct inputs: the line&apos;s residuals say little about nonlinearity.</source>
        <translation>Только {distinct} различных входных воздействий: остатки прямой мало говорят о нелинейности.</translation>
    </message>
    <message>
        <source>K2 needs at least {needed} distinct inputs and 4 positions; this plan has {distinct} and {n}.</source>
        <translation>Для K2 нужно не менее {needed} различных входных воздействий и 4 положений; в этом плане {distinct} и {n}.</translation>
    </message>
    <message>
        <source>Misalignment is not in this model: its share of each reading (−μ33·sin δ cos h − μ34·sin h) shows in the residuals, the nonlinearity and K2; the least-squares calibration separates it.</source>
        <translation>Несоосность не входит в эту модель: её доля в каждом отсчёте (−μ33·sin δ cos h − μ34·sin h) видна в остатках, нелинейности и K2; калибровка методом наименьших квадратов её отделяет.</translation>
    </message>
    <message>
        <source>Recording {name!r} does not say its generator frequency (no generator event, no f_Hz=… in its notes, its name not “50 Hz”): left out.</source>
        <translation>Запись {name!r} не указывает частоту генератора (нет события генератора, нет f_Hz=… в примечаниях, имя не «50 Гц»): отброшена.</translation>
    </message>
    <message>
        <source>Recording {name!r}: {reason} Left out.</source>
        <translation>Запись {name!r}: {reason} Отброшена.</translation>
    </message>
    <message>
        <source>It cannot be read ({reason}).</source>
        <translation>Его не удаётся прочитать ({reason}).</translation>
    </message>
    <message>
        <source>The file is empty.</source>
        <translation>Файл пуст.</translation>
    </message>
    <message>
        <source>The header has no column {column} (the frequency table needs f_Hz, amplitude_V).</source>
        <translation>В заголовке нет столбца {column} (таблице частот нужны f_Hz, amplitude_V).</translation>
    </message>
    <message>
        <source>Row {row}: f_Hz and amplitude_V must be numbers.</source>
        <translation>Строка {row}: f_Hz и amplitude_V должны быть числами.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): codes clipped, left out.</source>
        <translation>Положение {number} (h = {h:g}°, δ = {delta:g}°): коды упёрлись в край диапазона, отброшено.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): left out.</source>
        <translation>Положение {number} (h = {h:g}°, δ = {delta:g}°): отброшено.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): {lost} samples were lost.</source>
        <translation>Положение {number} (h = {h:g}°, δ = {delta:g}°): потеряно {lost} отсчётов.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): its spread is far above the others&apos;; measure it again.</source>
        <translation>Положение {number} (h = {h:g}°, δ = {delta:g}°): его разброс намного больше, чем у других; измерьте его снова.</translation>
    </message>
    <message>
        <source>Too few positions: {n} usable, at least {needed} needed.</source>
        <translation>Слишком мало положений: пригодных {n}, нужно не менее {needed}.</translation>
    </message>
    <message>
        <source>The factory method needs positions 1–4 (h = 0°; δ = 0°, 180°, 90°, 270°); missing: {missing}.</source>
        <translation>Заводской методике нужны положения 1–4 (h = 0°; δ = 0°, 180°, 90°, 270°); не хватает: {missing}.</translation>
    </message>
    <message>
        <source>The Fourier reduction needs every position at one tilt h.</source>
        <translation>Фурье-обработке нужны все положения при одном наклоне h.</translation>
    </message>
    <message>
        <source>All positions are at the same angles: there is nothing to calibrate by.</source>
        <translation>Все положения при одинаковых углах: калибровать не по чему.</translation>
    </message>
    <message>
        <source>Line {line}: an angle is not a number.</source>
        <translation>Строка {line}: угол не является числом.</translation>
    </message>
    <message>
        <source>Line {line}: the tilt h must be 0…90° (got {h:g}°).</source>
        <translation>Строка {line}: наклон h должен быть 0…90° (получено {h:g}°).</translation>
    </message>
    <message>
        <source>Line {line}: expected two numbers, h and δ (got {text!r}).</source>
        <translation>Строка {line}: ожидались два числа, h и δ (получено {text!r}).</translation>
    </message>
    <message>
        <source>The plan has no positions.</source>
        <translation>В плане нет положений.</translation>
    </message>
    <message>
        <source>The file is larger than {mb} MB.</source>
        <translation>Файл больше {mb} МБ.</translation>
    </message>
    <message>
        <source>The header has no column {column} (a plan needs h_deg and delta_deg).</source>
        <translation>В заголовке нет столбца {column} (плану нужны h_deg и delta_deg).</translation>
    </message>
    <message>
        <source>Line {line}: h_deg and delta_deg must be numbers.</source>
        <translation>Строка {line}: h_deg и delta_deg должны быть числами.</translation>
    </message>
    <message>
        <source>Recording {name!r} has no channel {channel}.</source>
        <translation>В записи {name!r} нет канала {channel}.</translation>
    </message>
    <message>
        <source>Recording {name!r} says nothing of the head&apos;s angles (no head events, no h_deg=…, delta_deg=… in its name or notes): left out.</source>
        <translation>Запись {name!r} ничего не говорит об углах головки (нет событий головки, нет h_deg=…, delta_deg=… в имени или примечаниях): отброшена.</translation>
    </message>
    <message>
        <source>Recording {name!r} is shorter than one measurement: left out.</source>
        <translation>Запись {name!r} короче одного измерения: отброшена.</translation>
    </message>
    <message>
        <source>The header has no column {column} (a positions CSV needs h_deg, delta_deg, U_V).</source>
        <translation>В заголовке нет столбца {column} (CSV положений нужны h_deg, delta_deg, U_V).</translation>
    </message>
    <message>
        <source>Row {row}: {column} is not a number ({text!r}).</source>
        <translation>Строка {row}: {column} не является числом ({text!r}).</translation>
    </message>
    <message>
        <source>The file has a header but no rows.</source>
        <translation>В файле есть заголовок, но нет строк.</translation>
    </message>
    <message>
        <source>Found {found} still segments in the recording, but {given} positions&apos; angles given.</source>
        <translation>В записи найдено {found} неподвижных участков, но заданы углы {given} положений.</translation>
    </message>
</context>
<context>
    <name>CalibrationFigure</name>
    <message>
        <source>Residuals: dashed ±2σ, outliers in red. Output: the positions and the fitted line.</source>
        <translation>Остатки: штриховые ±2σ, выбросы красным. Выход: положения и аппроксимирующая прямая.</translation>
    </message>
    <message>
        <source>Residuals per position</source>
        <translation>Остатки по положениям</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Положение</translation>
    </message>
    <message>
        <source>Residual, mV</source>
        <translation>Остаток, мВ</translation>
    </message>
    <message>
        <source>Output against input</source>
        <translation>Выход в зависимости от входа</translation>
    </message>
    <message>
        <source>a = cos δ cos h, g</source>
        <translation>a = cos δ cos h, g</translation>
    </message>
    <message>
        <source>U, V</source>
        <translation>U, В</translation>
    </message>
</context>
<context>
    <name>CalibrationTab</name>
    <message>
        <source>Positions and results</source>
        <translation>Положения и результаты</translation>
    </message>
    <message>
        <source>Frequency check</source>
        <translation>Частотная проверка</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Экспортировать таблицу</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Сохранить изображение</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Изображение PNG (*.png);;Рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>not determined</source>
        <translation>не определено</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>соответствует</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>не соответствует</translation>
    </message>
    <message>
        <source>inconclusive</source>
        <translation>неопределённо</translation>
    </message>
    <message>
        <source>h = {0:g}°, δ = {1:g}°</source>
        <translation>h = {0:g}°, δ = {1:g}°</translation>
    </message>
</context>
<context>
    <name>Channels</name>
    <message>
        <source>The name must be 1 to {0} characters.</source>
        <extracomment>AT-1104 datasheet: a current output of 1 mA/g (± 15 %), made a voltage by the load resistor. AT-1104 temperature output: −2.7 V at normal conditions (20 °C), 8 mV/°C. Where scale and offset come from (&quot;&quot;, &quot;nominal …&quot;, &quot;calibration …&quot;), for the exports&apos; metadata.</extracomment>
        <translation>Имя должно содержать от 1 до {0} символов.</translation>
    </message>
    <message>
        <source>The unit must be at most {0} characters.</source>
        <translation>Единица должна содержать не более {0} символов.</translation>
    </message>
    <message>
        <source>The scale must be a number from 1e-12 to 1e12, not 0.</source>
        <translation>Масштаб должен быть числом от 1e-12 до 1e12, не 0.</translation>
    </message>
    <message>
        <source>The offset must be a number within ±1e12.</source>
        <translation>Смещение должно быть числом в пределах ±1e12.</translation>
    </message>
    <message>
        <source>The range&apos;s top must be above its bottom.</source>
        <translation>Верх диапазона должен быть выше низа.</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>Температура</translation>
    </message>
    <message>
        <source>Channel {0}</source>
        <translation>Канал {0}</translation>
    </message>
</context>
<context>
    <name>ChannelsDialog</name>
    <message>
        <source>Channels</source>
        <translation>Каналы</translation>
    </message>
    <message>
        <source>Shown</source>
        <translation>Показан</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Имя</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Единица</translation>
    </message>
    <message>
        <source>Scale, unit/V</source>
        <translation>Масштаб, ед./В</translation>
    </message>
    <message>
        <source>Offset, unit</source>
        <translation>Смещение, ед.</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Цвет</translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation>Автодиапазон</translation>
    </message>
    <message>
        <source>Range from</source>
        <translation>Диапазон от</translation>
    </message>
    <message>
        <source>Range to</source>
        <translation>Диапазон до</translation>
    </message>
    <message>
        <source>The load resistor that makes the AT-1104&apos;s current a voltage</source>
        <translation>Нагрузочный резистор, превращающий ток AT-1104 в напряжение</translation>
    </message>
    <message>
        <source>In g (1 mA/g over R)</source>
        <translation>В g (1 мА/g на R)</translation>
    </message>
    <message>
        <source>In °C (temperature output)</source>
        <translation>В °C (температурный выход)</translation>
    </message>
    <message>
        <source>In volts</source>
        <translation>В вольтах</translation>
    </message>
    <message>
        <source>Selected channel:</source>
        <translation>Выбранный канал:</translation>
    </message>
    <message>
        <source>R =</source>
        <translation>R =</translation>
    </message>
    <message>
        <source>value = scale × volts + offset. Codes and volts are always kept; the unit is how plots, statistics and exports show them.</source>
        <translation>значение = масштаб × вольты + смещение. Коды и вольты сохраняются всегда; единица — это то, как их показывают графики, статистика и экспорт.</translation>
    </message>
    <message>
        <source>Double-click to choose the colour</source>
        <translation>Дважды щёлкните, чтобы выбрать цвет</translation>
    </message>
    <message>
        <source>Channel {0}: {1}</source>
        <translation>Канал {0}: {1}</translation>
    </message>
</context>
<context>
    <name>CorrelationView</name>
    <message>
        <source>Autocorrelation (task 9)</source>
        <translation>Автокорреляция (задание 9)</translation>
    </message>
    <message>
        <source>lag, s</source>
        <translation>сдвиг, с</translation>
    </message>
    <message>
        <source>K(τ), V²</source>
        <translation>K(τ), В²</translation>
    </message>
    <message>
        <source>Biased: sums / N</source>
        <translation>Смещённая: суммы / N</translation>
    </message>
    <message>
        <source>Unbiased: sums / (N − k)</source>
        <translation>Несмещённая: суммы / (N − k)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>измеренная</translation>
    </message>
    <message>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <source>No autocorrelation in this result (spectra were not asked for).</source>
        <translation>В этом результате нет автокорреляции (спектры не запрашивали).</translation>
    </message>
    <message>
        <source>{0}, fitted to the ACF</source>
        <translation>{0}, аппроксимированная по АКФ</translation>
    </message>
    <message>
        <source>Products within each of {0} gap-free segment(s), {1} samples, about their mean {2} V; lags 0 … {3} s ({4} lags).</source>
        <translation>Произведения внутри каждого из {0} участков без пропусков, {1} отсчётов, относительно их среднего {2} В; сдвиги 0 … {3} с ({4} сдвигов).</translation>
    </message>
</context>
<context>
    <name>CsvSource</name>
    <message>
        <source>Open a positions CSV…</source>
        <translation>Открыть CSV положений…</translation>
    </message>
    <message>
        <source>A header with h_deg, delta_deg and U_V (other columns ignored), one row per measurement; consecutive rows at the same angles are one position.</source>
        <translation>Заголовок с h_deg, delta_deg и U_V (прочие столбцы игнорируются), одна строка на измерение; идущие подряд строки с одинаковыми углами — одно положение.</translation>
    </message>
    <message>
        <source>Open a positions CSV</source>
        <translation>Открыть CSV положений</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Файлы CSV (*.csv *.txt);;Все файлы (*)</translation>
    </message>
</context>
<context>
    <name>Device</name>
    <message>
        <source>{port} is in use by another program (close the Arduino IDE, Thonny, PuTTY, a serial monitor or another Gyrosoft that has it open).</source>
        <translation>{port} занят другой программой (закройте Arduino IDE, Thonny, PuTTY, монитор порта или другой Gyrosoft, который его открыл).</translation>
    </message>
    <message>
        <source>Connection to {port} lost; reconnecting</source>
        <translation>Соединение с {port} потеряно; переподключение</translation>
    </message>
    <message>
        <source>no port given</source>
        <translation>порт не указан</translation>
    </message>
    <message>
        <source>format must be binary or ascii (got {value!r})</source>
        <translation>format должен быть binary или ascii (получено {value!r})</translation>
    </message>
    <message>
        <source>values must be codes or volts (got {value!r})</source>
        <translation>values должно быть codes или volts (получено {value!r})</translation>
    </message>
    <message>
        <source>bits must be 1…16 (got {value})</source>
        <translation>bits должно быть 1…16 (получено {value})</translation>
    </message>
    <message>
        <source>baud must be 50…100000000 (got {value})</source>
        <translation>baud должна быть 50…100000000 (получено {value})</translation>
    </message>
    <message>
        <source>oversample must be 1…1024 (got {value})</source>
        <translation>oversample должно быть 1…1024 (получено {value})</translation>
    </message>
    <message>
        <source>silence_s must be positive (got {value})</source>
        <translation>silence_s должно быть положительным (получено {value})</translation>
    </message>
    <message>
        <source>{port}: {reason}</source>
        <translation>{port}: {reason}</translation>
    </message>
    <message>
        <source>{port}: bytes arrive but no valid frame in {s:g} s ({n:,} bytes): wrong baud rate or format? (baud {baud}, {format} format)</source>
        <translation>{port}: байты приходят, но ни одного правильного кадра за {s:g} с ({n:,} байтов): неверная скорость или формат? (скорость {baud} бод, формат {format})</translation>
    </message>
    <message>
        <source>No data from {port} for {s:g} s: is the device connected and sending? (baud {baud}, {format} format)</source>
        <translation>Нет данных от {port} в течение {s:g} с: подключено ли устройство и передаёт ли оно данные? (скорость {baud} бод, формат {format})</translation>
    </message>
    <message>
        <source>Cannot open {port}: {reason}</source>
        <translation>Не удаётся открыть {port}: {reason}</translation>
    </message>
    <message>
        <source>{port} takes the sample period in whole microseconds; Step/Points gives {us:.4f} µs. Choose Step and Points whose ratio is a whole number of µs.</source>
        <translation>{port} принимает период дискретизации в целых микросекундах; Шаг/Точки даёт {us:.4f} мкс. Выберите Шаг и Точки, отношение которых — целое число мкс.</translation>
    </message>
    <message>
        <source>{port} kept sending ({n:,} bytes) but did not answer {command} within {s:g} s: the board is too busy streaming to read commands; choose a longer sample period or less oversampling</source>
        <translation>{port} продолжал передавать ({n:,} байтов), но не ответил на {command} за {s:g} с: плата слишком занята передачей, чтобы читать команды; выберите больший период дискретизации или меньшую передискретизацию</translation>
    </message>
    <message>
        <source>{port} did not answer {command} within {s:g} s and sent nothing: is the board connected, running its firmware, and is this its port?</source>
        <translation>{port} не ответил на {command} за {s:g} с и ничего не передал: подключена ли плата, работает ли её прошивка и её ли это порт?</translation>
    </message>
    <message>
        <source>{port} refused {command!r}: no reason given</source>
        <translation>{port} отклонил {command!r}: причина не указана</translation>
    </message>
    <message>
        <source>{port} refused {command!r}: {reason}</source>
        <translation>{port} отклонил {command!r}: {reason}</translation>
    </message>
    <message>
        <source>{port} answered {command} with {answer!r}, not OK or ERR</source>
        <translation>{port} ответил на {command} строкой {answer!r}, а не OK или ERR</translation>
    </message>
    <message>
        <source>{port} sends {channels} channels of {bits}-bit codes; the settings say {set_channels} channels of {set_bits} bits</source>
        <translation>{port} передаёт {channels} каналов {bits}-битных кодов; в настройках {set_channels} каналов по {set_bits} бит</translation>
    </message>
    <message>
        <source>Lost the connection to {port}: {reason}</source>
        <translation>Потеряно соединение с {port}: {reason}</translation>
    </message>
    <message>
        <source>Connection to {port} lost; reconnecting…</source>
        <translation>Соединение с {port} потеряно; переподключение…</translation>
    </message>
    <message>
        <source>the board did not answer yet</source>
        <translation>плата ещё не ответила</translation>
    </message>
    <message>
        <source>Simulator: {problems}</source>
        <translation>Симулятор: {problems}</translation>
    </message>
    <message>
        <source>Simulator: configure() must come before start()</source>
        <translation>Симулятор: configure() должен предшествовать start()</translation>
    </message>
    <message>
        <source>Simulator: read_block() before start()</source>
        <translation>Симулятор: read_block() до start()</translation>
    </message>
    <message>
        <source>Cannot replay {file}: {reason}</source>
        <translation>Не удаётся воспроизвести {file}: {reason}</translation>
    </message>
    <message>
        <source>{name} must be positive (got {value})</source>
        <translation>{name} должен быть положительным (получено {value})</translation>
    </message>
    <message>
        <source>pace must be &apos;realtime&apos; or &apos;fast&apos; (got {value!r})</source>
        <translation>pace должен быть &apos;realtime&apos; или &apos;fast&apos; (получено {value!r})</translation>
    </message>
    <message>
        <source>seed must be 0 or more (got {value})</source>
        <translation>seed должен быть 0 или больше (получено {value})</translation>
    </message>
    <message>
        <source>h_deg must be 0…90 (got {value:g})</source>
        <translation>h_deg должен быть 0…90 (получено {value:g})</translation>
    </message>
    <message>
        <source>delta_deg must be 0 or more and below 360 (got {value:g})</source>
        <translation>delta_deg должен быть не меньше 0 и меньше 360 (получено {value:g})</translation>
    </message>
    <message>
        <source>latitude_deg must be −90…90 (got {value})</source>
        <translation>latitude_deg должна быть −90…90 (получено {value})</translation>
    </message>
    <message>
        <source>{name} must be 0 or more (got {value})</source>
        <translation>{name} должен быть 0 или больше (получено {value})</translation>
    </message>
    <message>
        <source>{name} must be a finite number (got {value})</source>
        <translation>{name} должен быть конечным числом (получено {value})</translation>
    </message>
    <message>
        <source>{name} must be from {low:g} to {high:g} (got {value:g})</source>
        <translation>{name} должен быть от {low:g} до {high:g} (получено {value:g})</translation>
    </message>
    <message>
        <source>device spec {spec!r}: {detail}</source>
        <translation>описание устройства {spec!r}: {detail}</translation>
    </message>
    <message>
        <source>expected name=value, got {part!r}</source>
        <translation>ожидалось имя=значение, получено {part!r}</translation>
    </message>
    <message>
        <source>{name}={raw!r} is not a yes/no value (1/0)</source>
        <translation>{name}={raw!r} не является значением да/нет (1/0)</translation>
    </message>
    <message>
        <source>{name}={raw!r} is not a whole number</source>
        <translation>{name}={raw!r} не является целым числом</translation>
    </message>
    <message>
        <source>{name}={raw!r} is not a number</source>
        <translation>{name}={raw!r} не является числом</translation>
    </message>
    <message>
        <source>unknown simulator parameter {name!r} (known: {known})</source>
        <translation>неизвестный параметр симулятора {name!r} (известные: {known})</translation>
    </message>
    <message>
        <source>name the file to replay, e.g. replay:run.txt</source>
        <translation>укажите файл для воспроизведения, напр. replay:run.txt</translation>
    </message>
    <message>
        <source>unknown device kind {kind!r} (known: {known})</source>
        <translation>неизвестный вид устройства {kind!r} (известные: {known})</translation>
    </message>
</context>
<context>
    <name>DevicePanel</name>
    <message>
        <source>Simulator of the bench</source>
        <translation>Симулятор стенда</translation>
    </message>
    <message>
        <source>Serial port (ADC board)</source>
        <translation>Последовательный порт (плата АЦП)</translation>
    </message>
    <message>
        <source>Replay a recorded file</source>
        <translation>Воспроизвести записанный файл</translation>
    </message>
    <message>
        <source>e.g. seed=3, white_v=0.002 (empty: defaults)</source>
        <extracomment>Each field&apos;s message line, by field: &quot;sim_options&quot;, &quot;port&quot;, &quot;baud&quot;, &quot;replay_file&quot;, and &quot;device&quot; for what belongs to no field shown (an option kept from a typed spec).</extracomment>
        <translation>напр., seed=3, white_v=0.002 (пусто: по умолчанию)</translation>
    </message>
    <message>
        <source>Options:</source>
        <translation>Параметры:</translation>
    </message>
    <message>
        <source>A port, or any pyserial URL: socket://host:port, rfc2217://…, loop://</source>
        <translation>Порт или любой URL pyserial: socket://host:port, rfc2217://…, loop://</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Обновить</translation>
    </message>
    <message>
        <source>Binary frames (every lost sample detected)</source>
        <translation>Двоичные кадры (обнаруживается каждый потерянный отсчёт)</translation>
    </message>
    <message>
        <source>ASCII lines (cannot detect a lost line)</source>
        <translation>Строки ASCII (потерянную строку не обнаружить)</translation>
    </message>
    <message>
        <source>ADC codes</source>
        <translation>Коды АЦП</translation>
    </message>
    <message>
        <source>Volts</source>
        <translation>Вольты</translation>
    </message>
    <message>
        <source>Reconnect automatically</source>
        <translation>Переподключаться автоматически</translation>
    </message>
    <message>
        <source>When the port vanishes, wait for it and resume as a new segment</source>
        <translation>Когда порт пропадает, ждать его и продолжить новым сегментом</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Порт:</translation>
    </message>
    <message>
        <source>Baud rate:</source>
        <translation>Скорость, бод:</translation>
    </message>
    <message>
        <source>DTR:</source>
        <translation>DTR:</translation>
    </message>
    <message>
        <source>RTS:</source>
        <translation>RTS:</translation>
    </message>
    <message>
        <source>Stream:</source>
        <translation>Поток:</translation>
    </message>
    <message>
        <source>ASCII values are:</source>
        <translation>Значения ASCII — это:</translation>
    </message>
    <message>
        <source>ADC resolution, bits:</source>
        <translation>Разрядность АЦП, бит:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Файл:</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Вкл.</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Выкл.</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Воспроизвести запись</translation>
    </message>
    <message>
        <source>Recordings (*.txt *.tsv *.xlsx)</source>
        <translation>Записи (*.txt *.tsv *.xlsx)</translation>
    </message>
    <message>
        <source>Choose the file to replay.</source>
        <translation>Выберите файл для воспроизведения.</translation>
    </message>
    <message>
        <source>There is no file “{0}”: choose the file to replay.</source>
        <translation>Файла «{0}» нет: выберите файл для воспроизведения.</translation>
    </message>
    <message>
        <source>Choose the port the board is connected to.</source>
        <translation>Выберите порт, к которому подключена плата.</translation>
    </message>
    <message>
        <source>No serial port was found: connect the board and press Refresh, or type the port&apos;s name.</source>
        <translation>Последовательный порт не найден: подключите плату и нажмите «Обновить» или введите имя порта.</translation>
    </message>
    <message>
        <source>“{0}” is not a baud rate: choose one from the list, or type a whole number from {1} to {2}.</source>
        <translation>«{0}» — не скорость передачи: выберите из списка или введите целое число от {1} до {2}.</translation>
    </message>
    <message>
        <source>These simulator options cannot be used: {0}.</source>
        <translation>Эти параметры симулятора нельзя использовать: {0}.</translation>
    </message>
    <message>
        <source>These port options cannot be used: {0}.</source>
        <translation>Эти параметры порта нельзя использовать: {0}.</translation>
    </message>
    <message>
        <source>Binary frames always carry ADC codes: this is for ASCII lines.</source>
        <translation>Двоичные кадры всегда несут коды АЦП: это для строк ASCII.</translation>
    </message>
</context>
<context>
    <name>Devices</name>
    <message>
        <source>Simulator (seed {0})</source>
        <translation>Симулятор (зерно {0})</translation>
    </message>
    <message>
        <source>Serial device on {0} (listen-only)</source>
        <translation>Последовательное устройство на {0} (только прослушивание)</translation>
    </message>
    <message>
        <source>Replay of {0}</source>
        <translation>Воспроизведение {0}</translation>
    </message>
    <message>
        <source>{0} on {1}</source>
        <translation>{0} на {1}</translation>
    </message>
</context>
<context>
    <name>Engine</name>
    <message>
        <source>stopped by the user</source>
        <translation>остановлено пользователем</translation>
    </message>
    <message>
        <source>recording length reached</source>
        <translation>достигнута длительность записи</translation>
    </message>
    <message>
        <source>end of the device&apos;s data</source>
        <translation>конец данных устройства</translation>
    </message>
    <message>
        <source>the recording filled the memory set aside for it: export it, then start again</source>
        <translation>запись заполнила выделенную для неё память: экспортируйте её, затем начните снова</translation>
    </message>
    <message>
        <source>write error: {reason}</source>
        <translation>ошибка записи: {reason}</translation>
    </message>
    <message>
        <source>device error: {reason}</source>
        <translation>ошибка устройства: {reason}</translation>
    </message>
    <message>
        <source>internal error: {reason}</source>
        <translation>внутренняя ошибка: {reason}</translation>
    </message>
    <message>
        <source>Internal error in acquisition: {reason}</source>
        <translation>Внутренняя ошибка сбора данных: {reason}</translation>
    </message>
    <message>
        <source>Could not finish writing the recording: {reason}</source>
        <translation>Не удалось завершить запись: {reason}</translation>
    </message>
    <message>
        <source>device error: {note}: not back by the end of the recording length ({s:g} s)</source>
        <translation>ошибка устройства: {note}: не восстановилось до конца длительности записи ({s:g} с)</translation>
    </message>
    <message>
        <source>device error: the device sent nothing in the last {s:g} s of the recording length</source>
        <translation>ошибка устройства: устройство ничего не передавало в последние {s:g} с длительности записи</translation>
    </message>
</context>
<context>
    <name>Export</name>
    <message>
        <source>{file}: a byte order mark is offered for .csv only</source>
        <translation>{file}: метка порядка байтов (BOM) возможна только для .csv</translation>
    </message>
    <message>
        <source>{file}: unknown export format {suffix!r}; use one of {known}</source>
        <translation>{file}: неизвестный формат экспорта {suffix!r}; используйте один из {known}</translation>
    </message>
    <message>
        <source>{file}: the recording holds no samples yet</source>
        <translation>{file}: запись ещё не содержит отсчётов</translation>
    </message>
    <message>
        <source>{file}: the old program&apos;s layout is offered for .xlsx only</source>
        <translation>{file}: компоновка старой программы доступна только для .xlsx</translation>
    </message>
    <message>
        <source>{file}: the span chosen holds no samples</source>
        <translation>{file}: выбранный промежуток не содержит отсчётов</translation>
    </message>
    <message>
        <source>{file}: {n:,} samples × {channels} channels are too many for a MATLAB format 5 file (4 GiB a variable); export a time span, or use .csv</source>
        <translation>{file}: {n:,} отсчётов × {channels} каналов — слишком много для файла MATLAB формата 5 (4 ГиБ на переменную); экспортируйте промежуток времени или используйте .csv</translation>
    </message>
    <message>
        <source>{file}: a .mat export of {n:,} samples needs about {need:.1f} GiB of memory, more than the {budget:.1f} GiB allowed (half of this machine&apos;s); export a time span, or use .csv, which streams</source>
        <translation>{file}: экспорт .mat из {n:,} отсчётов требует около {need:.1f} ГиБ памяти, больше разрешённых {budget:.1f} ГиБ (половины памяти этого компьютера); экспортируйте промежуток времени или используйте .csv, который пишется потоком</translation>
    </message>
    <message>
        <source>{file}: cannot be written: {reason}</source>
        <translation>{file}: не удаётся записать: {reason}</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>диск заполнен</translation>
    </message>
    <message>
        <source>the disk is full (or the file grew past the largest the system allows)</source>
        <translation>диск заполнен (или файл превысил наибольший размер, допустимый системой)</translation>
    </message>
    <message>
        <source>the folder is on a read-only medium</source>
        <translation>папка на носителе только для чтения</translation>
    </message>
    <message>
        <source>no permission to write in that folder</source>
        <translation>нет разрешения на запись в эту папку</translation>
    </message>
    <message>
        <source>the file name is too long</source>
        <translation>имя файла слишком длинное</translation>
    </message>
    <message>
        <source>that is a folder, not a file</source>
        <translation>это папка, а не файл</translation>
    </message>
    <message>
        <source>the folder does not exist</source>
        <translation>папка не существует</translation>
    </message>
    <message>
        <source>the disk quota is used up</source>
        <translation>дисковая квота исчерпана</translation>
    </message>
    <message>
        <source>{file}: the folder {folder} does not exist</source>
        <translation>{file}: папка {folder} не существует</translation>
    </message>
    <message>
        <source>{file}…: the file name is too long ({size} characters; at most {limit})</source>
        <translation>{file}…: имя файла слишком длинное ({size} символов; не более {limit})</translation>
    </message>
    <message>
        <source>{file}: that is a folder, not a file</source>
        <translation>{file}: это папка, а не файл</translation>
    </message>
    <message>
        <source>{file}: the session holds no recordings</source>
        <translation>{file}: сеанс не содержит записей</translation>
    </message>
    <message>
        <source>{file}: no recording of the session holds samples</source>
        <translation>{file}: ни одна запись сеанса не содержит отсчётов</translation>
    </message>
    <message>
        <source>{file}: {reason}</source>
        <translation>{file}: {reason}</translation>
    </message>
    <message>
        <source>{file}: the old program&apos;s layout holds at most {most:,} samples per channel (Excel&apos;s limit is {columns:,} columns); this recording has {n:,}. Use the standard layout, which has no such limit.</source>
        <translation>{file}: компоновка старой программы вмещает не более {most:,} отсчётов на канал (предел Excel — {columns:,} столбцов); в этой записи их {n:,}. Используйте стандартную компоновку, у которой такого предела нет.</translation>
    </message>
</context>
<context>
    <name>ExportDialog</name>
    <message>
        <source>Text, tab-separated (*.txt)</source>
        <translation>Текст, разделённый табуляцией (*.txt)</translation>
    </message>
    <message>
        <source>CSV, comma-separated (*.csv)</source>
        <translation>CSV, разделённый запятыми (*.csv)</translation>
    </message>
    <message>
        <source>MATLAB / Octave (*.mat)</source>
        <translation>MATLAB / Octave (*.mat)</translation>
    </message>
    <message>
        <source>Export to Excel</source>
        <translation>Экспорт в Excel</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Экспорт</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>Time and one column per channel</source>
        <translation>Время и по столбцу на канал</translation>
    </message>
    <message>
        <source>Old Gyrosoft: channels in rows (up to 16,383 samples)</source>
        <translation>Старый Gyrosoft: каналы в строках (до 16 383 отсчётов)</translation>
    </message>
    <message>
        <source>Only the span shown in the plot: {0:.6g} … {1:.6g} s</source>
        <translation>Только участок, показанный на графике: {0:.6g} … {1:.6g} с</translation>
    </message>
    <message>
        <source>This recording</source>
        <translation>Эта запись</translation>
    </message>
    <message>
        <source>The whole session: {0} recordings, a sheet each, and a summary</source>
        <translation>Весь сеанс: {0} записей, по листу на каждую, и сводка</translation>
    </message>
    <message>
        <source>Point: 0.994 (English Excel, numpy, MATLAB)</source>
        <translation>Точка: 0.994 (английский Excel, numpy, MATLAB)</translation>
    </message>
    <message>
        <source>Comma: 0,994 (Ukrainian and Russian Excel)</source>
        <translation>Запятая: 0,994 (украинский и русский Excel)</translation>
    </message>
    <message>
        <source>UTF-8 with BOM (for Excel: Cyrillic reads right)</source>
        <translation>UTF-8 с BOM (для Excel: кириллица читается правильно)</translation>
    </message>
    <message>
        <source>UTF-8 without BOM (for pandas, numpy, MATLAB)</source>
        <translation>UTF-8 без BOM (для pandas, numpy, MATLAB)</translation>
    </message>
    <message>
        <source>Open the file when done</source>
        <translation>Открыть файл по завершении</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Файл:</translation>
    </message>
    <message>
        <source>What:</source>
        <translation>Что:</translation>
    </message>
    <message>
        <source>Layout:</source>
        <translation>Компоновка:</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Формат:</translation>
    </message>
    <message>
        <source>Decimal mark:</source>
        <translation>Десятичный знак:</translation>
    </message>
    <message>
        <source>Encoding:</source>
        <translation>Кодировка:</translation>
    </message>
    <message>
        <source>Excel workbook (*.xlsx)</source>
        <translation>Книга Excel (*.xlsx)</translation>
    </message>
    <message>
        <source>Choose a file in an existing folder.</source>
        <translation>Выберите файл в существующей папке.</translation>
    </message>
</context>
<context>
    <name>Files</name>
    <message>
        <source>{path} is in use by another program (close it in Excel and try again)</source>
        <translation>{path} открыт другой программой (закройте его в Excel и попробуйте ещё раз)</translation>
    </message>
    <message>
        <source>{name}: {base} is a device name Windows reserves, with any extension; choose another</source>
        <translation>{name}: {base} — имя устройства, зарезервированное Windows с любым расширением; выберите другое</translation>
    </message>
    <message>
        <source>{name}: Windows does not allow {chars} in a file name</source>
        <translation>{name}: Windows не допускает {chars} в имени файла</translation>
    </message>
    <message>
        <source>{name}: Windows drops a trailing dot or space from a file name; remove it</source>
        <translation>{name}: Windows отбрасывает точку или пробел в конце имени файла; уберите их</translation>
    </message>
    <message>
        <source>{name}: the path is {length} characters long; on Windows it can be at most {limit} (choose a shorter folder or name)</source>
        <translation>{name}: длина пути {length} символов; в Windows — не более {limit} (выберите более короткую папку или имя)</translation>
    </message>
</context>
<context>
    <name>HeadPanel</name>
    <message>
        <source>Set</source>
        <extracomment>The factory method&apos;s four positions, in order: (label, δ in degrees) with h = 0.</extracomment>
        <translation>Установить</translation>
    </message>
    <message>
        <source>Tilt h:</source>
        <translation>Наклон h:</translation>
    </message>
    <message>
        <source>Rotation δ:</source>
        <translation>Поворот δ:</translation>
    </message>
    <message>
        <source>Position {0}</source>
        <translation>Положение {0}</translation>
    </message>
    <message>
        <source>h = 0°, δ = {0:g}°</source>
        <translation>h = 0°, δ = {0:g}°</translation>
    </message>
    <message>
        <source>Record these angles</source>
        <translation>Записать эти углы</translation>
    </message>
    <message>
        <source>Turn the dividing head by hand, then enter the angles it was set to: they are recorded with the data (nothing is moved).</source>
        <translation>Поверните делительную головку вручную, затем введите углы, на которые она установлена: они записываются вместе с данными (ничто не перемещается).</translation>
    </message>
</context>
<context>
    <name>Import</name>
    <message>
        <source>{file}: not a file</source>
        <translation>{file}: не файл</translation>
    </message>
    <message>
        <source>{file}: cannot be read ({reason})</source>
        <translation>{file}: не удаётся прочитать ({reason})</translation>
    </message>
    <message>
        <source>{file}: empty file</source>
        <translation>{file}: пустой файл</translation>
    </message>
    <message>
        <source>{file}: refused: {size:,} bytes is more than the {limit:,} bytes ({mib} MiB) a file to import may have</source>
        <translation>{file}: отклонено: {size:,} байтов — больше {limit:,} байтов ({mib} МиБ), допустимых для импортируемого файла</translation>
    </message>
    <message>
        <source>not a zip archive, as an xlsx is</source>
        <translation>не zip-архив, которым является xlsx</translation>
    </message>
    <message>
        <source>not an Excel 97-2003 (BIFF) file</source>
        <translation>не файл Excel 97-2003 (BIFF)</translation>
    </message>
    <message>
        <source>{file}: not a readable {kind} workbook: {what}; nor a text table ({reason})</source>
        <translation>{file}: не читаемая книга {kind}: {what}; и не текстовая таблица ({reason})</translation>
    </message>
    <message>
        <source>{file}: refused: more than {limit:,} bytes</source>
        <translation>{file}: отклонено: более {limit:,} байтов</translation>
    </message>
    <message>
        <source>{file}: an old Gyrosoft table holds no sample rate: it must be given (samples/s per channel, e.g. --sample-rate HZ)</source>
        <translation>{file}: таблица старого Gyrosoft не содержит частоты дискретизации: её нужно указать (отсчётов/с на канал, напр. --sample-rate HZ)</translation>
    </message>
    <message>
        <source>{file}: the file&apos;s own sample rate is {own:g} Hz, not the {given:g} Hz given</source>
        <translation>{file}: собственная частота дискретизации файла — {own:g} Гц, а не указанные {given:g} Гц</translation>
    </message>
    <message>
        <source>{value!r} is not a number</source>
        <translation>{value!r} не является числом</translation>
    </message>
    <message>
        <source>{file}: sheet {sheet} is empty</source>
        <translation>{file}: лист {sheet} пуст</translation>
    </message>
    <message>
        <source>{file}: not a readable xls workbook ({kind}: {reason})</source>
        <translation>{file}: не читаемая книга xls ({kind}: {reason})</translation>
    </message>
    <message>
        <source>line {line}</source>
        <translation>строка {line}</translation>
    </message>
    <message>
        <source>sheet {sheet}, row {row}</source>
        <translation>лист {sheet}, строка {row}</translation>
    </message>
    <message>
        <source>line {line}, column {column}</source>
        <translation>строка {line}, столбец {column}</translation>
    </message>
    <message>
        <source>sheet {sheet}, cell {cell}</source>
        <translation>лист {sheet}, ячейка {cell}</translation>
    </message>
    <message>
        <source>{file}: {place}: {problem}</source>
        <translation>{file}: {place}: {problem}</translation>
    </message>
    <message>
        <source>{value!r} is not a finite number</source>
        <translation>{value!r} не является конечным числом</translation>
    </message>
    <message>
        <source>an empty cell where a number belongs</source>
        <translation>пустая ячейка там, где должно быть число</translation>
    </message>
    <message>
        <source>{value!r} has {mark!r} as its decimal mark, {first} has {had!r}</source>
        <translation>{value!r} имеет десятичный знак {mark!r}, а {first} — {had!r}</translation>
    </message>
    <message>
        <source>{value!r} is too large a number</source>
        <translation>{value!r} — слишком большое число</translation>
    </message>
    <message>
        <source>a new table begins before any &apos;Канал&apos; row of the one above</source>
        <translation>новая таблица начинается раньше любой строки &apos;Канал&apos; предыдущей</translation>
    </message>
    <message>
        <source>expected the title {title!r} first</source>
        <translation>сначала ожидался заголовок {title!r}</translation>
    </message>
    <message>
        <source>a second row of sample indices, with no &apos;Канал&apos; row after the first</source>
        <translation>вторая строка номеров отсчётов без строки &apos;Канал&apos; после первой</translation>
    </message>
    <message>
        <source>{label!r} before any row of sample indices</source>
        <translation>{label!r} раньше любой строки номеров отсчётов</translation>
    </message>
    <message>
        <source>{label!r} a second time in the table of {place}</source>
        <translation>{label!r} второй раз в таблице ({place})</translation>
    </message>
    <message>
        <source>{label} has {k} values, fewer than the {n} sample indices of {place}</source>
        <translation>{label} имеет {k} значений, меньше {n} номеров отсчётов ({place})</translation>
    </message>
    <message>
        <source>{label} has {k} values, more than the {n} sample indices of {place}</source>
        <translation>{label} имеет {k} значений, больше {n} номеров отсчётов ({place})</translation>
    </message>
    <message>
        <source>{label!r}: expected &apos;Канал N&apos;, a row of sample indices or {title!r}</source>
        <translation>{label!r}: ожидался &apos;Канал N&apos;, строка номеров отсчётов или {title!r}</translation>
    </message>
    <message>
        <source>{file}: an old Gyrosoft table with no row of sample indices</source>
        <translation>{file}: таблица старого Gyrosoft без строки номеров отсчётов</translation>
    </message>
    <message>
        <source>{file}: {place}: sample indices with no &apos;Канал&apos; row after them</source>
        <translation>{file}: {place}: номера отсчётов без строки &apos;Канал&apos; после них</translation>
    </message>
    <message>
        <source>{file}: {place}: this table has the channels {these}, the first one {first}</source>
        <translation>{file}: {place}: в этой таблице каналы {these}, в первой — {first}</translation>
    </message>
    <message>
        <source>sample index {index} after {before}: the indices must increase (tables in order, none repeated)</source>
        <translation>номер отсчёта {index} после {before}: номера должны возрастать (таблицы по порядку, без повторов)</translation>
    </message>
    <message>
        <source>{value!r} is not a whole sample index</source>
        <translation>{value!r} не является целым номером отсчёта</translation>
    </message>
    <message>
        <source>a row of sample indices with none in it</source>
        <translation>строка номеров отсчётов без единого номера</translation>
    </message>
    <message>
        <source>{file}: not valid UTF-16 text (byte {byte})</source>
        <translation>{file}: неправильный текст UTF-16 (байт {byte})</translation>
    </message>
    <message>
        <source>{file}: not a text table: a binary file (it holds NUL bytes)</source>
        <translation>{file}: не текстовая таблица: двоичный файл (содержит байты NUL)</translation>
    </message>
    <message>
        <source>{file}: line {line}: neither UTF-8 nor cp1251 (Russian Windows) text</source>
        <translation>{file}: строка {line}: текст ни в UTF-8, ни в cp1251 (русская Windows)</translation>
    </message>
    <message>
        <source>{file}: no table in it (only blank or comment lines)</source>
        <translation>{file}: таблицы нет (только пустые строки или комментарии)</translation>
    </message>
    <message>
        <source>{file}: line {line}: an old Gyrosoft table, but not tab- or ;-separated</source>
        <translation>{file}: строка {line}: таблица старого Gyrosoft, но не разделённая табуляциями или ;</translation>
    </message>
    <message>
        <source>{file}: no rows of data after the header (line {line})</source>
        <translation>{file}: после заголовка (строка {line}) нет строк данных</translation>
    </message>
    <message>
        <source>line {line}: {n} cells, the header (line {header}) has {k}</source>
        <translation>строка {line}: ячеек {n}, а в заголовке (строка {header}) — {k}</translation>
    </message>
    <message>
        <source>{file}: {place}</source>
        <translation>{file}: {place}</translation>
    </message>
    <message>
        <source>{file}: line {line}: not a table Gyrosoft knows: expected the old Gyrosoft layout ({title!r} first), a Gyrosoft export, or a header row, then rows of a time in seconds and one value per channel, separated by commas, semicolons or tabs</source>
        <translation>{file}: строка {line}: таблица, неизвестная Gyrosoft: ожидалась компоновка старого Gyrosoft ({title!r} сначала), экспорт Gyrosoft или строка заголовка, а далее строки со временем в секундах и значением на каждый канал, разделённые запятыми, точками с запятой или табуляциями</translation>
    </message>
    <message>
        <source>the header (line {line})</source>
        <translation>заголовок (строка {line})</translation>
    </message>
    <message>
        <source>{cell!r} is not a number</source>
        <translation>{cell!r} не является числом</translation>
    </message>
    <message>
        <source>{cell!r} has {other!r} as its decimal mark, {at} has {mark!r}</source>
        <translation>{cell!r} имеет десятичный знак {other!r}, а {at} — {mark!r}</translation>
    </message>
    <message>
        <source>{file}: {reason}</source>
        <translation>{file}: {reason}</translation>
    </message>
    <message>
        <source>{file}: no rows of data after {place}</source>
        <translation>{file}: нет строк данных после: {place}</translation>
    </message>
    <message>
        <source>{file}: {n} columns, {place} has {k}</source>
        <translation>{file}: столбцов {n}, а {place} имеет {k}</translation>
    </message>
    <message>
        <source>{file}: a time column and at least one channel are needed</source>
        <translation>{file}: нужны столбец времени и хотя бы один канал</translation>
    </message>
    <message>
        <source>{file}: line {line}: a number too large for a float</source>
        <translation>{file}: строка {line}: число, слишком большое для числа с плавающей запятой</translation>
    </message>
    <message>
        <source>{file}: line {line}: {n} cells, {place} has {k}</source>
        <translation>{file}: строка {line}: ячеек {n}, а {place} имеет {k}</translation>
    </message>
    <message>
        <source>{file}: {place}: an empty cell</source>
        <translation>{file}: {place}: пустая ячейка</translation>
    </message>
    <message>
        <source>{file}: line {line}: the time {t!r} s does not come after {before!r} s</source>
        <translation>{file}: строка {line}: время {t!r} с не следует за {before!r} с</translation>
    </message>
    <message>
        <source>{file}: one row: its sample rate cannot be told from its time; give it</source>
        <translation>{file}: одна строка: частоту дискретизации не определить по её времени; укажите её</translation>
    </message>
    <message>
        <source>{file}: line {line}: the time {t!r} s is not on the {rate:g} Hz sample clock of the other rows (times must be uniform to {tolerance:g} of a period; missing rows may only skip whole periods)</source>
        <translation>{file}: строка {line}: время {t!r} с не лежит на сетке дискретизации {rate:g} Гц других строк (время должно быть равномерным с точностью до {tolerance:g} периода; пропущенные строки могут пропускать только целые периоды)</translation>
    </message>
    <message>
        <source>{error} (sheet {sheet}, row {row})</source>
        <translation>{error} (лист {sheet}, строка {row})</translation>
    </message>
    <message>
        <source>{file}: {place}: {value!r}: neither the old Gyrosoft layout ({title!r} in the first row) nor a Gyrosoft export (sheets Data and Metadata)</source>
        <translation>{file}: {place}: {value!r}: ни компоновка старого Gyrosoft ({title!r} в первой строке), ни экспорт Gyrosoft (листы Data и Metadata)</translation>
    </message>
    <message>
        <source>{file}: unusable rate or conversion in the metadata ({reason})</source>
        <translation>{file}: непригодная частота или преобразование в метаданных ({reason})</translation>
    </message>
    <message>
        <source>{file}: {label}, sample {index}: not a value of the ADC the metadata describes (edited by hand?)</source>
        <translation>{file}: {label}, отсчёт {index}: не значение АЦП, описанного в метаданных (отредактировано вручную?)</translation>
    </message>
    <message>
        <source>{file}: a workbook without sheets</source>
        <translation>{file}: книга без листов</translation>
    </message>
    <message>
        <source>{file}: {place}: {value!r}: not the old Gyrosoft layout ({title!r} in the first row)</source>
        <translation>{file}: {place}: {value!r}: не компоновка старого Gyrosoft ({title!r} в первой строке)</translation>
    </message>
    <message>
        <source>{file}: no such file</source>
        <translation>{file}: такого файла нет</translation>
    </message>
    <message>
        <source>{file}: {channels} channels; Gyrosoft handles at most {most}</source>
        <translation>{file}: {channels} каналов; Gyrosoft обрабатывает не более {most}</translation>
    </message>
    <message>
        <source>{file}: holds volts as recorded (an imported table), not ADC codes: it cannot be read back as a device&apos;s codes</source>
        <translation>{file}: содержит вольты, как они записаны (импортированная таблица), а не коды АЦП: его нельзя прочитать как коды устройства</translation>
    </message>
    <message>
        <source>{file}: not a Gyrosoft recording (.txt, .tsv, .csv or .xlsx)</source>
        <translation>{file}: не запись Gyrosoft (.txt, .tsv, .csv или .xlsx)</translation>
    </message>
    <message>
        <source>{file}: no column header after the metadata</source>
        <translation>{file}: после метаданных нет заголовка столбцов</translation>
    </message>
    <message>
        <source>{file}: not a text file in UTF-8</source>
        <translation>{file}: не текстовый файл в UTF-8</translation>
    </message>
    <message>
        <source>line {line}: {text}</source>
        <translation>строка {line}: {text}</translation>
    </message>
    <message>
        <source>{file}: reading xlsx needs the defusedxml package (protection against XML entity attacks); install it</source>
        <translation>{file}: для чтения xlsx нужен пакет defusedxml (защита от атак через сущности XML); установите его</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook: not a zip archive, as an xlsx is</source>
        <translation>{file}: не читаемая книга xlsx: не zip-архив, которым является xlsx</translation>
    </message>
    <message>
        <source>{file}: refused: the zip holds {n:,} files, more than the {most:,} an xlsx may have</source>
        <translation>{file}: отклонено: zip содержит {n:,} файлов, больше {most:,}, которые может иметь xlsx</translation>
    </message>
    <message>
        <source>{file}: refused: it would unpack to {total:,} bytes, more than the limit of {limit:,} bytes ({mib} MiB) for an xlsx (a zip bomb?)</source>
        <translation>{file}: отклонено: распаковался бы в {total:,} байтов, больше предела {limit:,} байтов ({mib} МиБ) для xlsx (zip-бомба?)</translation>
    </message>
    <message>
        <source>{file}: refused: {member} would unpack {ratio:,.0f} times its packed size, more than the limit of {limit} (a zip bomb?)</source>
        <translation>{file}: отклонено: {member} распаковался бы в {ratio:,.0f} раз больше сжатого размера, сверх предела {limit} (zip-бомба?)</translation>
    </message>
    <message>
        <source>{file}: refused: {member} declares a document type or entities, which no xlsx needs (an XML entity attack?)</source>
        <translation>{file}: отклонено: {member} объявляет тип документа или сущности, которые ни одному xlsx не нужны (атака через сущности XML?)</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook: truncated or damaged ({reason})</source>
        <translation>{file}: не читаемая книга xlsx: обрезана или повреждена ({reason})</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook: refused: its XML declares entities or a document type, which no xlsx needs (an XML entity attack?) ({kind})</source>
        <translation>{file}: не читаемая книга xlsx: отклонено: её XML объявляет сущности или тип документа, которые ни одному xlsx не нужны (атака через сущности XML?) ({kind})</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook ({kind}: {reason})</source>
        <translation>{file}: не читаемая книга xlsx ({kind}: {reason})</translation>
    </message>
    <message>
        <source>{file}: no Data and Metadata sheets: not a Gyrosoft export</source>
        <translation>{file}: нет листов Data и Metadata: не экспорт Gyrosoft</translation>
    </message>
    <message>
        <source>{file}: unusable sample_rate_hz in the metadata ({reason})</source>
        <translation>{file}: непригодное sample_rate_hz в метаданных ({reason})</translation>
    </message>
    <message>
        <source>{file}: row {row}: the time is not on the sample clock the metadata describes (edited by hand?)</source>
        <translation>{file}: строка {row}: время не лежит на сетке дискретизации, описанной в метаданных (отредактировано вручную?)</translation>
    </message>
    <message>
        <source>{file}: the metadata says {claim} (edited by hand?)</source>
        <translation>{file}: в метаданных указано {claim} (отредактировано вручную?)</translation>
    </message>
    <message>
        <source>{claimed!r} channels; the table has {n}</source>
        <translation>каналов: {claimed!r}; в таблице их {n}</translation>
    </message>
    <message>
        <source>{claimed!r} samples per channel; the table has {n}</source>
        <translation>отсчётов на канал: {claimed!r}; в таблице их {n}</translation>
    </message>
    <message>
        <source>gaps: {text!r}, not a list of {{index, count}}</source>
        <translation>пропуски: {text!r}, а не список {{index, count}}</translation>
    </message>
    <message>
        <source>events: {text!r}, not a list of {{index, kind, …}}</source>
        <translation>события: {text!r}, а не список {{index, kind, …}}</translation>
    </message>
    <message>
        <source>no gap of {n} samples at sample {index}, where the rows have one</source>
        <translation>нет пропуска в {n} отсчётов на отсчёте {index}, где он есть в строках</translation>
    </message>
    <message>
        <source>{lost!r} samples lost; its gaps add up to {n}</source>
        <translation>потеряно отсчётов: {lost!r}; её пропуски в сумме дают {n}</translation>
    </message>
    <message>
        <source>{file}: the metadata lacks {key!r}: not a Gyrosoft export</source>
        <translation>{file}: в метаданных нет {key!r}: не экспорт Gyrosoft</translation>
    </message>
    <message>
        <source>{file}: the old program&apos;s layout (channels in rows) holds no sample rate or ADC description: not a Gyrosoft export that can be read back</source>
        <translation>{file}: компоновка старой программы (каналы в строках) не содержит частоты дискретизации или описания АЦП: это не экспорт Gyrosoft, который можно прочитать обратно</translation>
    </message>
    <message>
        <source>{file}: sheet {sheet}, row {row}: not a row of numbers</source>
        <translation>{file}: лист {sheet}, строка {row}: не строка чисел</translation>
    </message>
    <message>
        <source>{file}: unusable conversion in the metadata ({reason})</source>
        <translation>{file}: непригодное преобразование в метаданных ({reason})</translation>
    </message>
    <message>
        <source>{file}: row {row}: values are not those of the ADC and sample clock the metadata describes (edited by hand?)</source>
        <translation>{file}: строка {row}: значения не соответствуют АЦП и сетке дискретизации, описанным в метаданных (отредактировано вручную?)</translation>
    </message>
    <message>
        <source>{file}: sample_rate_hz must be from {low:g} to {high:g} (got {rate!r})</source>
        <translation>{file}: sample_rate_hz должна быть от {low:g} до {high:g} (получено {rate!r})</translation>
    </message>
    <message>
        <source>{file}: no samples</source>
        <translation>{file}: нет отсчётов</translation>
    </message>
    <message>
        <source>{file}: expected a time column and one column per channel</source>
        <translation>{file}: ожидался столбец времени и по столбцу на канал</translation>
    </message>
    <message>
        <source>{file}: row {row}: a value that is not a number</source>
        <translation>{file}: строка {row}: значение, не являющееся числом</translation>
    </message>
</context>
<context>
    <name>Job</name>
    <message>
        <source>Cancel</source>
        <extracomment>The work ended: its result (None when cancelled or failed), the error sentence (&quot;&quot; if none) and whether it was cancelled.</extracomment>
        <translation>Отмена</translation>
    </message>
</context>
<context>
    <name>LivePlots</name>
    <message>
        <source>Time</source>
        <extracomment>The user panned or zoomed the time axis by hand (so following the latest data stopped). A cursor moved (its times in seconds, or None when the cursors are off).</extracomment>
        <translation>Время</translation>
    </message>
</context>
<context>
    <name>LiveSpectrum</name>
    <message>
        <source>Live: waiting for a recording to start (Start, or Record and analyse).</source>
        <extracomment>A new live estimate (a Spectrum, or None to hide it) and the sentence saying what it used.</extracomment>
        <translation>В реальном времени: ожидание начала записи (Пуск или «Записать и анализировать»).</translation>
    </message>
    <message>
        <source>Live: {0}</source>
        <translation>В реальном времени: {0}</translation>
    </message>
    <message>
        <source>Live: the last {0} s up to {1} s — {2} samples, {3} frames of {4}.</source>
        <translation>В реальном времени: последние {0} с до {1} с — {2} отсчётов, {3} кадров из {4}.</translation>
    </message>
</context>
<context>
    <name>LocalGravity</name>
    <message>
        <source>The lab&apos;s site (Kyiv, 50.45° N, 180 m)</source>
        <translation>Место лаборатории (Киев, 50,45° с. ш., 180 м)</translation>
    </message>
    <message>
        <source>g =</source>
        <translation>g =</translation>
    </message>
    <message>
        <source>At latitude</source>
        <translation>На широте</translation>
    </message>
    <message>
        <source>height</source>
        <translation>высота</translation>
    </message>
    <message>
        <source>Local g: {0:.5f} m/s²</source>
        <translation>Местное g: {0:.5f} м/с²</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Stored device unusable ({0}); using the simulator.</source>
        <translation>Сохранённое устройство непригодно ({0}); используется симулятор.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Пуск</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Стоп</translation>
    </message>
    <message>
        <source>Next position</source>
        <translation>Следующее положение</translation>
    </message>
    <message>
        <source>Settings…</source>
        <translation>Параметры…</translation>
    </message>
    <message>
        <source>Channels…</source>
        <translation>Каналы…</translation>
    </message>
    <message>
        <source>Axes…</source>
        <translation>Оси…</translation>
    </message>
    <message>
        <source>Follow the latest data</source>
        <translation>Следить за последними данными</translation>
    </message>
    <message>
        <source>Cursors</source>
        <translation>Курсоры</translation>
    </message>
    <message>
        <source>All channels in one plot</source>
        <translation>Все каналы на одном графике</translation>
    </message>
    <message>
        <source>Table of values</source>
        <translation>Таблица значений</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Статистика</translation>
    </message>
    <message>
        <source>Save picture…</source>
        <translation>Сохранить изображение…</translation>
    </message>
    <message>
        <source>Export to Excel…</source>
        <translation>Экспорт в Excel…</translation>
    </message>
    <message>
        <source>Export to text…</source>
        <translation>Экспорт в текст…</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Новый сеанс</translation>
    </message>
    <message>
        <source>Open session…</source>
        <translation>Открыть сеанс…</translation>
    </message>
    <message>
        <source>Save session as…</source>
        <translation>Сохранить сеанс как…</translation>
    </message>
    <message>
        <source>Lab report…</source>
        <translation>Лабораторный отчёт…</translation>
    </message>
    <message>
        <source>Import a table…</source>
        <translation>Импортировать таблицу…</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Выход</translation>
    </message>
    <message>
        <source>About Gyrosoft</source>
        <translation>О программе Gyrosoft</translation>
    </message>
    <message>
        <source>Acquisition</source>
        <translation>Сбор данных</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Калибровка</translation>
    </message>
    <message>
        <source>Spectra &amp;&amp; noise</source>
        <translation>Спектры и шум</translation>
    </message>
    <message>
        <source>Dividing head</source>
        <translation>Делительная головка</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Записи</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <source>Open recent</source>
        <translation>Недавние</translation>
    </message>
    <message>
        <source>&amp;Acquisition</source>
        <translation>&amp;Сбор данных</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Вид</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Язык</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Основная</translation>
    </message>
    <message>
        <source>Cannot start</source>
        <translation>Не удаётся начать</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Запуск…</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Остановка…</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Запись</translation>
    </message>
    <message>
        <source>Stopped: {0}</source>
        <translation>Остановлено: {0}</translation>
    </message>
    <message>
        <source>Acquisition stopped</source>
        <translation>Сбор данных остановлен</translation>
    </message>
    <message>
        <source>{0}

The {1} samples recorded before this are kept.</source>
        <translation>{0}

{1} отсчётов, записанных до этого, сохранены.</translation>
    </message>
    <message>
        <source>Simulator</source>
        <translation>Симулятор</translation>
    </message>
    <message>
        <source>Gyrosoft</source>
        <translation>Gyrosoft</translation>
    </message>
    <message>
        <source>Scratch session — Gyrosoft</source>
        <translation>Черновой сеанс — Gyrosoft</translation>
    </message>
    <message>
        <source>{0} — Gyrosoft</source>
        <translation>{0} — Gyrosoft</translation>
    </message>
    <message>
        <source>Dividing head: h = {0:g}°, δ = {1:g}°</source>
        <translation>Делительная головка: h = {0:g}°, δ = {1:g}°</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Сохранить изображение</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Изображение PNG (*.png);;Рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>Saved the picture as {0}</source>
        <translation>Изображение сохранено как {0}</translation>
    </message>
    <message>
        <source>Replace file?</source>
        <translation>Заменить файл?</translation>
    </message>
    <message>
        <source>{0} exists. Replace it?</source>
        <translation>{0} существует. Заменить его?</translation>
    </message>
    <message>
        <source>Writing {0}…</source>
        <translation>Запись {0}…</translation>
    </message>
    <message>
        <source>Exported {0} samples to {1}</source>
        <translation>Экспортировано {0} отсчётов в {1}</translation>
    </message>
    <message>
        <source>Export cancelled; no file was written.</source>
        <translation>Экспорт отменён; файл не записан.</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Экспорт не удался</translation>
    </message>
    <message>
        <source>Lab report</source>
        <translation>Лабораторный отчёт</translation>
    </message>
    <message>
        <source>PDF document (*.pdf);;HTML page (*.html)</source>
        <translation>Документ PDF (*.pdf);;Страница HTML (*.html)</translation>
    </message>
    <message>
        <source>Building the lab report…</source>
        <translation>Составление лабораторного отчёта…</translation>
    </message>
    <message>
        <source>Wrote the lab report to {0}</source>
        <translation>Лабораторный отчёт записан в {0}</translation>
    </message>
    <message>
        <source>Lab report cancelled; no file was written.</source>
        <translation>Лабораторный отчёт отменён; файл не записан.</translation>
    </message>
    <message>
        <source>Gyrosoft {0}

The lab program for the AT-1104 accelerometer on an optical dividing head: acquisition, statistics and export today, calibration and noise analysis next.</source>
        <translation>Gyrosoft {0}

Лабораторная программа для акселерометра AT-1104 на оптической делительной головке: сбор данных, статистика и экспорт, калибровка и анализ шума.</translation>
    </message>
    <message>
        <source>Imported as a new recording of the session</source>
        <translation>Импортировано как новая запись сеанса</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(пока нет)</translation>
    </message>
</context>
<context>
    <name>MethodBox</name>
    <message>
        <source>Factory method</source>
        <translation>Заводская методика</translation>
    </message>
    <message>
        <source>Static characteristic</source>
        <translation>Статическая характеристика</translation>
    </message>
    <message>
        <source>Least squares on the manual&apos;s model</source>
        <translation>Наименьшие квадраты по модели методички</translation>
    </message>
    <message>
        <source>Full turn by Fourier coefficients</source>
        <translation>Полный оборот по коэффициентам Фурье</translation>
    </message>
    <message>
        <source>Load resistor R:</source>
        <translation>Нагрузочный резистор R:</translation>
    </message>
    <message>
        <source>Gives Ki = Ku/R, judged against the datasheet&apos;s 1 mA/g ± 15 %</source>
        <translation>Даёт Ki = Ku/R, в сравнении с паспортными 1 мА/g ± 15 %</translation>
    </message>
    <message>
        <source>Nominal K:</source>
        <translation>Номинальный K:</translation>
    </message>
    <message>
        <source>The passport scale factor: δM = K/K_nominal − 1</source>
        <translation>Паспортный масштабный коэффициент: δM = K/K_nominal − 1</translation>
    </message>
    <message>
        <source>IEEE Std 1293 term: offered where the plan identifies it</source>
        <translation>Член по IEEE Std 1293: предлагается, где план его идентифицирует</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Метод:</translation>
    </message>
    <message>
        <source>Extra terms:</source>
        <translation>Дополнительные члены:</translation>
    </message>
</context>
<context>
    <name>ModelsView</name>
    <message>
        <source>{0} = {1:g} (fixed)</source>
        <translation>{0} = {1:g} (фиксировано)</translation>
    </message>
    <message>
        <source>Models fitted (tasks 11–12)</source>
        <extracomment>The user chose the model to draw (its name).</extracomment>
        <translation>Аппроксимированные модели (задания 11–12)</translation>
    </message>
    <message>
        <source>The PSD fits (Whittle likelihood on the Welch estimate, with a white floor) choose the model: the fewest parameters among those within 2 of the lowest AIC; a searched frequency counts 2·ln(bins). The ACF fits (least squares on the unbiased ACF) are the manual&apos;s task 11; their AIC compares them with one another only.</source>
        <translation>Аппроксимации СПМ (правдоподобие Уиттла по оценке Уэлча, с белым уровнем) выбирают модель: наименьшее число параметров среди тех, что в пределах 2 от наименьшего AIC; искомая частота считается как 2·ln(бинов). Аппроксимации АКФ (наименьшие квадраты по несмещённой АКФ) — это задание 11 методички; их AIC сравнивает их только между собой.</translation>
    </message>
    <message>
        <source>Model drawn:</source>
        <translation>Показанная модель:</translation>
    </message>
    <message>
        <source>No models in this result (spectra were not asked for).</source>
        <translation>В этом результате нет моделей (спектры не запрашивали).</translation>
    </message>
    <message>
        <source>chosen by AIC: {0}</source>
        <translation>выбрано по AIC: {0}</translation>
    </message>
    <message>
        <source>no model could be fitted</source>
        <translation>ни одну модель не удалось аппроксимировать</translation>
    </message>
    <message>
        <source>PSD</source>
        <translation>СПМ</translation>
    </message>
    <message>
        <source>ACF</source>
        <translation>АКФ</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <source>Fitted to</source>
        <translation>Аппроксимировано по</translation>
    </message>
    <message>
        <source>AIC</source>
        <translation>AIC</translation>
    </message>
    <message>
        <source>ΔAIC</source>
        <translation>ΔAIC</translation>
    </message>
    <message>
        <source>Residual RMS</source>
        <translation>СКЗ остатков</translation>
    </message>
    <message>
        <source>unit</source>
        <translation>единица</translation>
    </message>
    <message>
        <source>White floor a, V²/Hz</source>
        <translation>Белый уровень a, В²/Гц</translation>
    </message>
    <message>
        <source>Parameters ± standard errors</source>
        <translation>Параметры ± стандартные ошибки</translation>
    </message>
    <message>
        <source>{0}: {1};  one-sided {2}.</source>
        <translation>{0}: {1};  односторонний {2}.</translation>
    </message>
</context>
<context>
    <name>Noise</name>
    <message>
        <source>the confidence must be between 0 and 1, got {confidence}</source>
        <translation>доверительная вероятность должна быть между 0 и 1, получено {confidence}</translation>
    </message>
    <message>
        <source>too few samples for an Allan deviation: the longest gap-free run has {n}</source>
        <translation>слишком мало отсчётов для девиации Аллана: самый длинный участок без пропусков содержит {n}</translation>
    </message>
    <message>
        <source>too few spectral bins ({bins}) to fit {params} parameters</source>
        <translation>слишком мало спектральных бинов ({bins}), чтобы аппроксимировать {params} параметров</translation>
    </message>
    <message>
        <source>the fit did not converge</source>
        <translation>аппроксимация не сошлась</translation>
    </message>
    <message>
        <source>too few lags ({lags}) to fit {params} parameters</source>
        <translation>слишком мало сдвигов ({lags}), чтобы аппроксимировать {params} параметров</translation>
    </message>
    <message>
        <source>{equation};  plus white noise of intensity {a} V²/Hz (one-sided level {level})</source>
        <translation>{equation};  плюс белый шум интенсивности {a} В²/Гц (односторонний уровень {level})</translation>
    </message>
    <message>
        <source>ε(t) = {A}·cos(2π·{f0}·t + φ), φ uniform on [0, 2π): a sine, no noise filter</source>
        <translation>ε(t) = {A}·cos(2π·{f0}·t + φ), φ равномерна на [0, 2π): синусоида, без фильтра шума</translation>
    </message>
    <message>
        <source>ε(t) = {k}·w(t)</source>
        <translation>ε(t) = {k}·w(t)</translation>
    </message>
    <message>
        <source>ε = w(t) through an ideal low-pass at B = {B} Hz, level a = {a} V²/Hz: no finite-order filter</source>
        <translation>ε = w(t) через идеальный фильтр нижних частот с B = {B} Гц, уровень a = {a} В²/Гц: нет фильтра конечного порядка</translation>
    </message>
    <message>
        <source>no shaping filter: σ and μ must be positive (σ = {sigma}, μ = {mu})</source>
        <translation>нет формирующего фильтра: σ и μ должны быть положительными (σ = {sigma}, μ = {mu})</translation>
    </message>
    <message>
        <source>ε̇ + {mu}·ε = {gain}·w(t)   (μ = {mu} 1/s, σ√(2μ) = {gain})</source>
        <translation>ε̇ + {mu}·ε = {gain}·w(t)   (μ = {mu} 1/с, σ√(2μ) = {gain})</translation>
    </message>
    <message>
        <source>not a valid correlation function: |c|·ω0 = {cw0:.4g} exceeds b·μ = {bmu:.4g} (its spectral density would be negative), so no shaping filter exists</source>
        <translation>недопустимая корреляционная функция: |c|·ω0 = {cw0:.4g} превышает b·μ = {bmu:.4g} (её спектральная плотность была бы отрицательной), поэтому формирующего фильтра не существует</translation>
    </message>
    <message>
        <source>ε̈ + {two_mu}·ε̇ + {d2}·ε = {rhs}   (d² = μ² + ω0² = {d2} 1/s², β1 = σ√(2(bμ − cω0)) = {beta1}, β0 = dσ√(2(bμ + cω0)) = {beta0})</source>
        <translation>ε̈ + {two_mu}·ε̇ + {d2}·ε = {rhs}   (d² = μ² + ω0² = {d2} 1/с², β1 = σ√(2(bμ − cω0)) = {beta1}, β0 = dσ√(2(bμ + cω0)) = {beta0})</translation>
    </message>
    <message>
        <source>unknown window {window!r}</source>
        <translation>неизвестное окно {window!r}</translation>
    </message>
    <message>
        <source>the Welch segment must be at least 2 samples</source>
        <translation>сегмент Уэлча должен содержать не менее 2 отсчётов</translation>
    </message>
    <message>
        <source>the overlap must be from 0 up to (not including) 1, got {overlap}</source>
        <translation>перекрытие должно быть от 0 до 1 (не включая), получено {overlap}</translation>
    </message>
    <message>
        <source>no gap-free stretch is as long as one Welch segment ({length} samples; the longest has {longest})</source>
        <translation>ни один участок без пропусков не длиннее одного сегмента Уэлча ({length} отсчётов; самый длинный содержит {longest})</translation>
    </message>
    <message>
        <source>too few samples: {n} (at least {minimum} are needed)</source>
        <translation>слишком мало отсчётов: {n} (нужно не менее {minimum})</translation>
    </message>
    <message>
        <source>the signal holds values that are not finite numbers</source>
        <translation>сигнал содержит значения, не являющиеся конечными числами</translation>
    </message>
    <message>
        <source>the signal is constant ({value} V): it has no random component</source>
        <translation>сигнал постоянен ({value} В): в нём нет случайной составляющей</translation>
    </message>
    <message>
        <source>the Allan deviation used {used} of {total} samples (runs too short for 2τ0)</source>
        <translation>девиация Аллана использовала {used} из {total} отсчётов (участки слишком коротки для 2τ0)</translation>
    </message>
    <message>
        <source>too few samples for spectra: the longest gap-free run has {n}</source>
        <translation>слишком мало отсчётов для спектров: самый длинный участок без пропусков содержит {n}</translation>
    </message>
    <message>
        <source>Welch&apos;s estimate used {used} of {total} samples (stretches shorter than a frame)</source>
        <translation>оценка Уэлча использовала {used} из {total} отсчётов (участки короче кадра)</translation>
    </message>
    <message>
        <source>the periodogram is left out: {n} samples are more than {limit} (Welch&apos;s stands)</source>
        <translation>периодограмма пропущена: {n} отсчётов больше {limit} (оценка Уэлча остаётся)</translation>
    </message>
    <message>
        <source>no valid shaping filter to simulate</source>
        <translation>нет допустимого формирующего фильтра для моделирования</translation>
    </message>
</context>
<context>
    <name>NoiseForm</name>
    <message>
        <source>Only the span selected</source>
        <extracomment>The periodogram of a longer span is left out (Welch&apos;s stands): its bins, hundreds of thousands of numbers, would make the result kept in the session megabytes of JSON, which cannot be written or read without holding up the window.</extracomment>
        <translation>Только выбранный участок</translation>
    </message>
    <message>
        <source>The span selected on the Acquisition tab&apos;s plot: between the cursors, or in view</source>
        <translation>Участок, выбранный на графике вкладки «Сбор данных»: между курсорами или в видимой области</translation>
    </message>
    <message>
        <source>Analyse</source>
        <translation>Анализировать</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>Данные</translation>
    </message>
    <message>
        <source>Channel:</source>
        <translation>Канал:</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>автоматически</translation>
    </message>
    <message>
        <source>octave</source>
        <translation>октавные</translation>
    </message>
    <message>
        <source>dense, 10 a decade</source>
        <translation>плотные, 10 на декаду</translation>
    </message>
    <message>
        <source>Octave: τ of 1, 2, 4 … samples; dense: 10 τ per decade</source>
        <translation>Октавные: τ из 1, 2, 4 … отсчётов; плотные: 10 τ на декаду</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Параметры</translation>
    </message>
    <message>
        <source>Welch frame:</source>
        <translation>Кадр Уэлча:</translation>
    </message>
    <message>
        <source>Window:</source>
        <translation>Окно:</translation>
    </message>
    <message>
        <source>Overlap:</source>
        <translation>Перекрытие:</translation>
    </message>
    <message>
        <source>ACF lags up to:</source>
        <translation>Сдвиги АКФ до:</translation>
    </message>
    <message>
        <source>Allan τ:</source>
        <translation>τ Аллана:</translation>
    </message>
    <message>
        <source>Confidence:</source>
        <translation>Доверительная вероятность:</translation>
    </message>
    <message>
        <source>Record and analyse</source>
        <translation>Записать и анализировать</translation>
    </message>
    <message>
        <source>Record for the task</source>
        <translation>Запись для задания</translation>
    </message>
    <message>
        <source>Length:</source>
        <translation>Длительность:</translation>
    </message>
    <message>
        <source>Sample period:</source>
        <translation>Период дискретизации:</translation>
    </message>
    <message>
        <source>At the head&apos;s current position; your acquisition settings come back afterwards.</source>
        <translation>В текущем положении головки; ваши параметры сбора данных вернутся после этого.</translation>
    </message>
    <message>
        <source>Follow the recording</source>
        <translation>Следить за записью</translation>
    </message>
    <message>
        <source>Welch&apos;s estimate of the last seconds of the recording being made</source>
        <translation>Оценка Уэлча по последним секундам идущей записи</translation>
    </message>
    <message>
        <source>Live spectrum</source>
        <translation>Спектр в реальном времени</translation>
    </message>
    <message>
        <source>The last:</source>
        <translation>Последние:</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>Kept in the session</source>
        <translation>Сохранено в сеансе</translation>
    </message>
</context>
<context>
    <name>NoiseTab</name>
    <message>
        <source>Statistics</source>
        <extracomment>A result is shown (a NoiseResult): analysed, chosen from those kept, or restored. The simulated component (task 14) is drawn.</extracomment>
        <translation>Статистика</translation>
    </message>
    <message>
        <source>Correlation</source>
        <translation>Корреляция</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation>Спектр</translation>
    </message>
    <message>
        <source>Models</source>
        <translation>Модели</translation>
    </message>
    <message>
        <source>Shaping &amp;&amp; simulation</source>
        <translation>Формирование и моделирование</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Девиация Аллана</translation>
    </message>
    <message>
        <source>Channel {0}</source>
        <translation>Канал {0}</translation>
    </message>
    <message>
        <source>No recording shown: choose one in Recordings, or record.</source>
        <translation>Запись не показана: выберите её в «Записях» или запишите.</translation>
    </message>
    <message>
        <source>“{0}”, all of it.</source>
        <translation>«{0}», целиком.</translation>
    </message>
    <message>
        <source>“{0}”, selected: {1} s … {2} s.</source>
        <translation>«{0}», выбрано: {1} с … {2} с.</translation>
    </message>
    <message>
        <source>Nothing to analyse: choose a recording in Recordings, or record one.</source>
        <translation>Нечего анализировать: выберите запись в «Записях» или запишите её.</translation>
    </message>
    <message>
        <source>Analysing the random component…</source>
        <translation>Анализ случайной составляющей…</translation>
    </message>
    <message>
        <source>Analysing “{0}”…</source>
        <translation>Анализ «{0}»…</translation>
    </message>
    <message>
        <source>all</source>
        <translation>все</translation>
    </message>
    <message>
        <source>Cancelled; nothing was kept.</source>
        <translation>Отменено; ничего не сохранено.</translation>
    </message>
    <message>
        <source>Could not analyse: {0}</source>
        <translation>Не удалось проанализировать: {0}</translation>
    </message>
    <message>
        <source>Analysed {0} samples.</source>
        <translation>Проанализировано {0} отсчётов.</translation>
    </message>
    <message>
        <source>Kept in the session.</source>
        <translation>Сохранено в сеансе.</translation>
    </message>
    <message>
        <source>Not kept in the session: {0}</source>
        <translation>Не сохранено в сеансе: {0}</translation>
    </message>
    <message>
        <source>No result yet: choose a recording and a span, then Analyse.</source>
        <translation>Результата ещё нет: выберите запись и участок, затем «Анализировать».</translation>
    </message>
    <message>
        <source>&lt;b&gt;{0}&lt;/b&gt;, channel {1} ({2}): {3} s … {4} s, {5} samples at {6} S/s.</source>
        <translation>&lt;b&gt;{0}&lt;/b&gt;, канал {1} ({2}): {3} с … {4} с, {5} отсчётов при {6} отсч./с.</translation>
    </message>
    <message>
        <source>Simulating {0} samples…</source>
        <translation>Моделирование {0} отсчётов…</translation>
    </message>
    <message>
        <source>Could not simulate: {0}</source>
        <translation>Не удалось смоделировать: {0}</translation>
    </message>
    <message>
        <source>Recording {0} s at {1} ms for the task; it is analysed when it ends.</source>
        <translation>Запись {0} с с шагом {1} мс для задания; она будет проанализирована по завершении.</translation>
    </message>
    <message>
        <source>The task&apos;s recording failed: {0}</source>
        <translation>Запись для задания не удалась: {0}</translation>
    </message>
    <message>
        <source>The results kept in the session could not be read: {0}</source>
        <translation>Результаты, сохранённые в сеансе, не удалось прочитать: {0}</translation>
    </message>
    <message>
        <source>{0} (unreadable)</source>
        <translation>{0} (нечитаемый)</translation>
    </message>
    <message>
        <source>That result cannot be read by this version of Gyrosoft.</source>
        <translation>Этот результат не может прочитать эта версия Gyrosoft.</translation>
    </message>
    <message>
        <source>Shown as kept in the session.</source>
        <translation>Показано как сохранено в сеансе.</translation>
    </message>
</context>
<context>
    <name>PlanBox</name>
    <message>
        <source>Factory: positions 1–4</source>
        <extracomment>the method each plan is made for (the operator may choose another)</extracomment>
        <translation>Заводская: положения 1–4</translation>
    </message>
    <message>
        <source>Static: δ 0° → 180° → 0°</source>
        <translation>Статическая: δ 0° → 180° → 0°</translation>
    </message>
    <message>
        <source>Least squares: turns at tilts</source>
        <translation>Наименьшие квадраты: обороты при наклонах</translation>
    </message>
    <message>
        <source>Full turn in N steps</source>
        <translation>Полный оборот за N шагов</translation>
    </message>
    <message>
        <source>Custom plan</source>
        <translation>Свой план</translation>
    </message>
    <message>
        <source>h = 0°; δ = 0°, 180°, 90°, 270°</source>
        <translation>h = 0°; δ = 0°, 180°, 90°, 270°</translation>
    </message>
    <message>
        <source>and back (hysteresis)</source>
        <translation>и обратно (гистерезис)</translation>
    </message>
    <message>
        <source>Step of δ:</source>
        <translation>Шаг δ:</translation>
    </message>
    <message>
        <source>Tilt h:</source>
        <translation>Наклон h:</translation>
    </message>
    <message>
        <source>At least two tilts of different sin h separate Δa from μ34</source>
        <translation>Не менее двух наклонов с различным sin h отделяют Δa от μ34</translation>
    </message>
    <message>
        <source>Tilts h (°):</source>
        <translation>Наклоны h (°):</translation>
    </message>
    <message>
        <source>Steps N:</source>
        <translation>Шагов N:</translation>
    </message>
    <message>
        <source>One position a line: h δ (degrees)
0 0
0 90
45 180</source>
        <translation>Одно положение на строку: h δ (градусы)
0 0
0 90
45 180</translation>
    </message>
    <message>
        <source>Load a CSV…</source>
        <translation>Загрузить CSV…</translation>
    </message>
    <message>
        <source>A CSV with the columns h_deg and delta_deg (a positions CSV serves)</source>
        <translation>CSV со столбцами h_deg и delta_deg (подходит CSV положений)</translation>
    </message>
    <message>
        <source>One measurement is the mean of one Step of Points samples</source>
        <translation>Одно измерение — среднее одного Шага из Точек отсчётов</translation>
    </message>
    <message>
        <source>How long the head is left to settle after a turn before recording</source>
        <translation>Сколько головка успокаивается после поворота перед записью</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>План:</translation>
    </message>
    <message>
        <source>Measurements per position:</source>
        <translation>Измерений в положении:</translation>
    </message>
    <message>
        <source>Settle after a turn:</source>
        <translation>Успокоение после поворота:</translation>
    </message>
    <message>
        <source>Tilts must be numbers from 0 to 90°, separated by commas: “0, 45”.</source>
        <translation>Наклоны должны быть числами от 0 до 90° через запятую: «0, 45».</translation>
    </message>
    <message>
        <source>{0} positions</source>
        <translation>{0} положений</translation>
    </message>
    <message>
        <source>Load a plan</source>
        <translation>Загрузить план</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Файлы CSV (*.csv *.txt);;Все файлы (*)</translation>
    </message>
</context>
<context>
    <name>PlotPanel</name>
    <message>
        <source>Save…</source>
        <translation>Сохранить…</translation>
    </message>
    <message>
        <source>Save the picture as PNG or SVG</source>
        <translation>Сохранить изображение как PNG или SVG</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Сохранить изображение</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Изображение PNG (*.png);;Рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>Could not save {0}: {1}</source>
        <translation>Не удалось сохранить {0}: {1}</translation>
    </message>
</context>
<context>
    <name>PositionDialog</name>
    <message>
        <source>Next position</source>
        <translation>Следующее положение</translation>
    </message>
    <message>
        <source>Turn the dividing head to
h = {0:g}°,  δ = {1:g}°</source>
        <translation>Поверните делительную головку на
h = {0:g}°,  δ = {1:g}°</translation>
    </message>
    <message>
        <source>Tilt h as set:</source>
        <translation>Установленный наклон h:</translation>
    </message>
    <message>
        <source>Rotation δ as set:</source>
        <translation>Установленный поворот δ:</translation>
    </message>
    <message>
        <source>Record here</source>
        <translation>Записать здесь</translation>
    </message>
    <message>
        <source>then press Enter. Correct the angles if the head stands elsewhere.</source>
        <translation>затем нажмите Enter. Исправьте углы, если головка стоит иначе.</translation>
    </message>
</context>
<context>
    <name>PositionsModel</name>
    <message>
        <source>Use</source>
        <extracomment>the operator included or left out a position (its row)</extracomment>
        <translation>Исп.</translation>
    </message>
    <message>
        <source>h, °</source>
        <translation>h, °</translation>
    </message>
    <message>
        <source>δ, °</source>
        <translation>δ, °</translation>
    </message>
    <message>
        <source>Visit</source>
        <translation>Проход</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>Измерения</translation>
    </message>
    <message>
        <source>Mean U, V</source>
        <translation>Среднее U, В</translation>
    </message>
    <message>
        <source>± SE, mV</source>
        <translation>± СО, мВ</translation>
    </message>
    <message>
        <source>Spread, mV</source>
        <translation>Разброс, мВ</translation>
    </message>
    <message>
        <source>Flags</source>
        <translation>Отметки</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Источник</translation>
    </message>
    <message>
        <source>clipped ({0} codes at the range&apos;s end)</source>
        <translation>ограничено ({0} кодов на краю диапазона)</translation>
    </message>
    <message>
        <source>{0} samples lost</source>
        <translation>потеряно {0} отсчётов</translation>
    </message>
    <message>
        <source>spread far above the others&apos;</source>
        <translation>разброс намного больше, чем у других</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>no</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>Flagged: {0}. Select the row and measure it again.</source>
        <translation>Отмечено: {0}. Выберите строку и измерьте её снова.</translation>
    </message>
</context>
<context>
    <name>PositionsPage</name>
    <message>
        <source>A guided plan on the dividing head</source>
        <translation>Управляемый план на делительной головке</translation>
    </message>
    <message>
        <source>The session&apos;s recordings</source>
        <translation>Записи сеанса</translation>
    </message>
    <message>
        <source>Still segments of a recording</source>
        <translation>Неподвижные участки записи</translation>
    </message>
    <message>
        <source>A positions CSV</source>
        <translation>CSV положений</translation>
    </message>
    <message>
        <source>Start the plan</source>
        <translation>Начать план</translation>
    </message>
    <message>
        <source>Continue the plan</source>
        <translation>Продолжить план</translation>
    </message>
    <message>
        <source>The channel the accelerometer&apos;s output is on</source>
        <translation>Канал, на котором выход акселерометра</translation>
    </message>
    <message>
        <source>Positions</source>
        <translation>Положения</translation>
    </message>
    <message>
        <source>From:</source>
        <translation>Источник:</translation>
    </message>
    <message>
        <source>Channel:</source>
        <translation>Канал:</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Метод</translation>
    </message>
    <message>
        <source>What these positions determine (least squares)</source>
        <translation>Что определяют эти положения (наименьшие квадраты)</translation>
    </message>
    <message>
        <source>Measure again</source>
        <translation>Измерить снова</translation>
    </message>
    <message>
        <source>Record the selected positions again, replacing them</source>
        <translation>Записать выбранные положения снова, заменив их</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Убрать</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Экспорт…</translation>
    </message>
    <message>
        <source>Positions measured</source>
        <translation>Измеренные положения</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Имя</translation>
    </message>
    <message>
        <source>Keep in the session</source>
        <translation>Сохранить в сеансе</translation>
    </message>
    <message>
        <source>Apply to channel</source>
        <translation>Применить к каналу</translation>
    </message>
    <message>
        <source>The channel table shows this channel in g or m/s² from now on</source>
        <translation>Отныне таблица каналов показывает этот канал в g или м/с²</translation>
    </message>
    <message>
        <source>Kept:</source>
        <translation>Сохранено:</translation>
    </message>
    <message>
        <source>in</source>
        <translation>в</translation>
    </message>
    <message>
        <source>{0}, {1} positions</source>
        <translation>{0}, {1} положений</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Калибровка</translation>
    </message>
    <message>
        <source>A recording is going on: stop it before starting a plan.</source>
        <translation>Идёт запись: остановите её, прежде чем начать план.</translation>
    </message>
    <message>
        <source>Measuring position {0} again</source>
        <translation>Повторное измерение положения {0}</translation>
    </message>
    <message>
        <source>Position {0} of {1}</source>
        <translation>Положение {0} из {1}</translation>
    </message>
    <message>
        <source>Turn the dividing head to these angles, correct them below if it stands elsewhere, then press Enter.</source>
        <translation>Поверните делительную головку на эти углы, исправьте их ниже, если она стоит иначе, затем нажмите Enter.</translation>
    </message>
    <message>
        <source>The simulated head turns by itself.</source>
        <translation>Моделируемая головка поворачивается сама.</translation>
    </message>
    <message>
        <source>Settling for {0:g} s…</source>
        <translation>Успокоение {0:g} с…</translation>
    </message>
    <message>
        <source>Recording {0} measurements ({1:g} s)…</source>
        <translation>Запись {0} измерений ({1:g} с)…</translation>
    </message>
    <message>
        <source>The recording at {0} is shorter than one measurement.</source>
        <translation>Запись в {0} короче одного измерения.</translation>
    </message>
    <message>
        <source>Plan done: every position is measured.</source>
        <translation>План выполнен: каждое положение измерено.</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Готово</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>остановлено</translation>
    </message>
    <message>
        <source>Plan paused ({0}); {1} positions to go. Continue when ready.</source>
        <translation>План приостановлен ({0}); осталось {1} положений. Продолжите, когда будете готовы.</translation>
    </message>
    <message>
        <source>{0}: {1}</source>
        <translation>{0}: {1}</translation>
    </message>
    <message>
        <source>{0} positions from {1}.</source>
        <translation>{0} положений из {1}.</translation>
    </message>
    <message>
        <source>Reading positions…</source>
        <translation>Чтение положений…</translation>
    </message>
    <message>
        <source>the session&apos;s recordings</source>
        <translation>записи сеанса</translation>
    </message>
    <message>
        <source>still segments</source>
        <translation>неподвижные участки</translation>
    </message>
    <message>
        <source>No positions yet.</source>
        <translation>Положений ещё нет.</translation>
    </message>
    <message>
        <source>Could not keep it: {0}</source>
        <translation>Не удалось сохранить: {0}</translation>
    </message>
    <message>
        <source>Kept in the session as “{0}”.</source>
        <translation>Сохранено в сеансе как «{0}».</translation>
    </message>
    <message>
        <source>Its positions no longer give a result.</source>
        <translation>Его положения больше не дают результата.</translation>
    </message>
    <message>
        <source>Nothing to set: start a plan.</source>
        <translation>Нечего устанавливать: начните план.</translation>
    </message>
    <message>
        <source>There is no channel {0} in the channel table.</source>
        <translation>В таблице каналов нет канала {0}.</translation>
    </message>
    <message>
        <source>Channel {0} now shows {1}: (U − {2:.6g} V) / {3:.6g} V/g.</source>
        <translation>Канал {0} теперь показывает {1}: (U − {2:.6g} В) / {3:.6g} В/g.</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Экспортировать таблицу</translation>
    </message>
</context>
<context>
    <name>PromptPanel</name>
    <message>
        <source>Record here (Enter)</source>
        <translation>Записать здесь (Enter)</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>Пропустить</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Стоп</translation>
    </message>
    <message>
        <source>As set: h</source>
        <translation>Установлено: h</translation>
    </message>
    <message>
        <source>δ</source>
        <translation>δ</translation>
    </message>
    <message>
        <source>Nothing to set: start a plan.</source>
        <translation>Нечего устанавливать: начните план.</translation>
    </message>
</context>
<context>
    <name>QFileDialog</name>
    <message>
        <source>&amp;Look in:</source>
        <translation>&amp;Папка:</translation>
    </message>
    <message>
        <source>Files of &amp;type:</source>
        <translation>&amp;Тип файлов:</translation>
    </message>
</context>
<context>
    <name>Readout</name>
    <message>
        <source>Channel</source>
        <translation>Канал</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Среднее</translation>
    </message>
    <message>
        <source>Std dev</source>
        <translation>СКО</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>Мин.</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Макс.</translation>
    </message>
    <message>
        <source>Peak-to-peak</source>
        <translation>Размах</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>At T1</source>
        <translation>При T1</translation>
    </message>
    <message>
        <source>At T2</source>
        <translation>При T2</translation>
    </message>
    <message>
        <source>1 code</source>
        <translation>1 код</translation>
    </message>
    <message>
        <source>Mean, codes</source>
        <translation>Среднее, коды</translation>
    </message>
    <message>
        <source>Std dev, codes</source>
        <translation>СКО, коды</translation>
    </message>
    <message>
        <source>P-p, codes</source>
        <translation>Размах, коды</translation>
    </message>
    <message>
        <source>No data yet.</source>
        <translation>Данных ещё нет.</translation>
    </message>
    <message>
        <source>Between the cursors</source>
        <translation>Между курсорами</translation>
    </message>
    <message>
        <source>In view</source>
        <translation>В видимой области</translation>
    </message>
    <message>
        <source>{0}: T1 = {1:.4f} s, T2 = {2:.4f} s, ΔT = {3:.4f} s, {4} samples</source>
        <translation>{0}: T1 = {1:.4f} с, T2 = {2:.4f} с, ΔT = {3:.4f} с, {4} отсчётов</translation>
    </message>
    <message>
        <source>volts as recorded</source>
        <translation>вольты, как записано</translation>
    </message>
</context>
<context>
    <name>Recording</name>
    <message>
        <source>{file}: cannot start a recording: {reason}</source>
        <translation>{file}: не удаётся начать запись: {reason}</translation>
    </message>
    <message>
        <source>{file}: recording {id} is locked by another program</source>
        <translation>{file}: запись {id} заблокирована другой программой</translation>
    </message>
    <message>
        <source>{file}: up to {n:,} samples could not be written ({reason}); the rest is in the file</source>
        <translation>{file}: до {n:,} отсчётов не удалось записать ({reason}); остальное есть в файле</translation>
    </message>
    <message>
        <source>{file}: {reason}; the recording stopped: the {n:,} samples per channel ({s:.1f} s) committed before are kept in the file</source>
        <translation>{file}: {reason}; запись остановлена: {n:,} отсчётов на канал ({s:.1f} с), сохранённых ранее, остаются в файле</translation>
    </message>
</context>
<context>
    <name>RecordingBrowser</name>
    <message>
        <source>Name</source>
        <translation>Имя</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Длительность</translation>
    </message>
    <message>
        <source>h, °</source>
        <translation>h, °</translation>
    </message>
    <message>
        <source>δ, °</source>
        <translation>δ, °</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Среднее</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Состояние</translation>
    </message>
    <message>
        <source>Delete…</source>
        <translation>Удалить…</translation>
    </message>
    <message>
        <source>Notes: position, conditions, anything worth keeping</source>
        <translation>Примечания: положение, условия, всё, что стоит сохранить</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>Оператор:</translation>
    </message>
    <message>
        <source>Sensor serial:</source>
        <translation>Серийный номер датчика:</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>записывается</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>завершена</translation>
    </message>
    <message>
        <source>recovered after a crash</source>
        <translation>восстановлена после сбоя</translation>
    </message>
    <message>
        <source>, {0} lost</source>
        <translation>, потеряно {0}</translation>
    </message>
    <message>
        <source>Started {0} · {1} channels at {2:g} S/s · {3} samples
{4}</source>
        <translation>Начата {0} · {1} каналов при {2:g} отсч./с · {3} отсчётов
{4}</translation>
    </message>
    <message>
        <source>Imported from {0}</source>
        <translation>Импортировано из {0}</translation>
    </message>
    <message>
        <source>Delete recording?</source>
        <translation>Удалить запись?</translation>
    </message>
    <message>
        <source>Delete “{0}” and all its samples from the session? This cannot be undone.</source>
        <translation>Удалить «{0}» и все её отсчёты из сеанса? Это нельзя отменить.</translation>
    </message>
    <message>
        <source>Cannot delete</source>
        <translation>Не удаётся удалить</translation>
    </message>
    <message>
        <source>{0:.1f} s</source>
        <translation>{0:.1f} с</translation>
    </message>
</context>
<context>
    <name>RecordingsSource</name>
    <message>
        <source>Left out after every turn of the head inside a recording</source>
        <translation>Отбрасывается после каждого поворота головки внутри записи</translation>
    </message>
    <message>
        <source>Take positions from these recordings</source>
        <translation>Взять положения из этих записей</translation>
    </message>
    <message>
        <source>One position per recording (its head event, or h=…, δ=… in its name or notes), or one per turn of the head inside a recording:</source>
        <translation>Одно положение на запись (её событие головки или h=…, δ=… в имени или примечаниях) или по одному на каждый поворот головки внутри записи:</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Все</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Ни одной</translation>
    </message>
    <message>
        <source>Settle after a turn:</source>
        <translation>Успокоение после поворота:</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Factory method</source>
        <translation>Заводская методика</translation>
    </message>
    <message>
        <source>Static characteristic</source>
        <translation>Статическая характеристика</translation>
    </message>
    <message>
        <source>Noise analysis (statistics, histogram, ACF, PSD, models, shaping filter)</source>
        <translation>Анализ шума (статистика, гистограмма, АКФ, СПМ, модели, формирующий фильтр)</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Девиация Аллана</translation>
    </message>
    <message>
        <source>Least squares</source>
        <translation>Метод наименьших квадратов</translation>
    </message>
    <message>
        <source>Bandwidth</source>
        <translation>Полоса пропускания</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Сеанс</translation>
    </message>
    <message>
        <source>Sensor serial number</source>
        <translation>Серийный номер датчика</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Оператор</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>Дата (UTC)</translation>
    </message>
    <message>
        <source>Local g</source>
        <translation>Местное g</translation>
    </message>
    <message>
        <source>Amplifier gain</source>
        <translation>Коэффициент усиления</translation>
    </message>
    <message>
        <source>ADC input range</source>
        <translation>Входной диапазон АЦП</translation>
    </message>
    <message>
        <source>Step, points</source>
        <translation>Шаг, точки</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Устройство</translation>
    </message>
    <message>
        <source>Device identification</source>
        <translation>Идентификация устройства</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Записи</translation>
    </message>
    <message>
        <source>Program</source>
        <translation>Программа</translation>
    </message>
    <message>
        <source>Lab report</source>
        <translation>Лабораторный отчёт</translation>
    </message>
    <message>
        <source>AT-1104 accelerometer on an optical dividing head</source>
        <translation>Акселерометр AT-1104 на оптической делительной головке</translation>
    </message>
    <message>
        <source>Procedures without data in this session</source>
        <translation>Методики без данных в этом сеансе</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>соответствует</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>не соответствует</translation>
    </message>
    <message>
        <source>inconclusive</source>
        <translation>не определено</translation>
    </message>
    <message>
        <source>quantisation noise</source>
        <translation>шум квантования</translation>
    </message>
    <message>
        <source>velocity random walk</source>
        <translation>случайное блуждание скорости</translation>
    </message>
    <message>
        <source>bias instability</source>
        <translation>нестабильность смещения</translation>
    </message>
    <message>
        <source>acceleration random walk</source>
        <translation>случайное блуждание ускорения</translation>
    </message>
    <message>
        <source>As stored in the session: “{0}”.</source>
        <translation>Как сохранено в сеансе: «{0}».</translation>
    </message>
    <message>
        <source>Computed from the session&apos;s recordings for this report.</source>
        <translation>Вычислено по записям сеанса для этого отчёта.</translation>
    </message>
    <message>
        <source>Note: {0}</source>
        <translation>Примечание: {0}</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Величина</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значение</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Единица</translation>
    </message>
    <message>
        <source>Scale factor Ki, 1 mA/g ± 15 %</source>
        <translation>Масштабный коэффициент Ki, 1 мА/g ± 15 %</translation>
    </message>
    <message>
        <source>Null signal |A0| ≤ 20·10⁻³ g</source>
        <translation>Нулевой сигнал |A0| ≤ 20·10⁻³ g</translation>
    </message>
    <message>
        <source>Nonlinearity |H| ≤ 0.1 %</source>
        <translation>Нелинейность |H| ≤ 0,1 %</translation>
    </message>
    <message>
        <source>Datasheet limit</source>
        <translation>Допуск по паспорту</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Заключение</translation>
    </message>
    <message>
        <source>Positions 1–4: h = 0°; δ = 0°, 180°, 90°, 270°; readings per position: {0}.</source>
        <translation>Положения 1–4: h = 0°; δ = 0°, 180°, 90°, 270°; отсчётов на положение: {0}.</translation>
    </message>
    <message>
        <source>Factory method: results</source>
        <translation>Заводская методика: результаты</translation>
    </message>
    <message>
        <source>Factory method: against the datasheet</source>
        <translation>Заводская методика: сравнение с паспортом</translation>
    </message>
    <message>
        <source>bias</source>
        <translation>смещение</translation>
    </message>
    <message>
        <source>nonlinearity</source>
        <translation>нелинейность</translation>
    </message>
    <message>
        <source>residual std</source>
        <translation>СКО остатков</translation>
    </message>
    <message>
        <source>hysteresis</source>
        <translation>гистерезис</translation>
    </message>
    <message>
        <source>Static characteristic: the line U = K0 + K1·a</source>
        <translation>Статическая характеристика: прямая U = K0 + K1·a</translation>
    </message>
    <message>
        <source>Static characteristic U(a)</source>
        <translation>Статическая характеристика U(a)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>измеренная</translation>
    </message>
    <message>
        <source>fitted line</source>
        <translation>аппроксимирующая прямая</translation>
    </message>
    <message>
        <source>input a, g</source>
        <translation>вход a, g</translation>
    </message>
    <message>
        <source>output U, V</source>
        <translation>выход U, В</translation>
    </message>
    <message>
        <source>Static characteristic: residuals from the line</source>
        <translation>Статическая характеристика: остатки относительно прямой</translation>
    </message>
    <message>
        <source>residual, mV</source>
        <translation>остаток, мВ</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>число отсчётов</translation>
    </message>
    <message>
        <source>sample rate</source>
        <translation>частота дискретизации</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>среднее</translation>
    </message>
    <message>
        <source>standard deviation</source>
        <translation>среднеквадратическое отклонение</translation>
    </message>
    <message>
        <source>RMS instability</source>
        <translation>среднеквадратическая нестабильность</translation>
    </message>
    <message>
        <source>minimum</source>
        <translation>минимум</translation>
    </message>
    <message>
        <source>maximum</source>
        <translation>максимум</translation>
    </message>
    <message>
        <source>normality test p-value</source>
        <translation>p-значение теста на нормальность</translation>
    </message>
    <message>
        <source>Recording “{0}”, channel {1}: {2} samples at {3} Hz, {4} lost, {5} segment(s).</source>
        <translation>Запись «{0}», канал {1}: {2} отсчётов при {3} Гц, потеряно {4}, сегментов: {5}.</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Статистика</translation>
    </message>
    <message>
        <source>Statistics of the signal</source>
        <translation>Статистика сигнала</translation>
    </message>
    <message>
        <source>Histogram</source>
        <translation>Гистограмма</translation>
    </message>
    <message>
        <source>Histogram of the error and the normal density</source>
        <translation>Гистограмма погрешности и нормальная плотность</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>нормальная</translation>
    </message>
    <message>
        <source>signal − mean, mV</source>
        <translation>сигнал − среднее, мВ</translation>
    </message>
    <message>
        <source>density, 1/V</source>
        <translation>плотность, 1/В</translation>
    </message>
    <message>
        <source>Autocorrelation function</source>
        <translation>Автокорреляционная функция</translation>
    </message>
    <message>
        <source>Autocorrelation function (biased estimate)</source>
        <translation>Автокорреляционная функция (смещённая оценка)</translation>
    </message>
    <message>
        <source>lag, s</source>
        <translation>сдвиг, с</translation>
    </message>
    <message>
        <source>R(τ), mV²</source>
        <translation>R(τ), мВ²</translation>
    </message>
    <message>
        <source>Welch&apos;s estimate: {0}-sample {1} frames, {2} % overlap, {3} frames; area / variance = {4}.</source>
        <translation>Оценка Уэлча: кадры по {0} отсчётов, окно {1}, перекрытие {2} %, кадров: {3}; площадь / дисперсия = {4}.</translation>
    </message>
    <message>
        <source>Power spectral density</source>
        <translation>Спектральная плотность мощности</translation>
    </message>
    <message>
        <source>Power spectral density (Welch)</source>
        <translation>Спектральная плотность мощности (по Уэлчу)</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>PSD, V²/Hz</source>
        <translation>СПМ, В²/Гц</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Параметры</translation>
    </message>
    <message>
        <source>Best</source>
        <translation>Лучшая</translation>
    </message>
    <message>
        <source>Fitted correlation models</source>
        <translation>Аппроксимированные корреляционные модели</translation>
    </message>
    <message>
        <source>The manual&apos;s models fitted to the PSD</source>
        <translation>Модели методички, аппроксимированные по СПМ</translation>
    </message>
    <message>
        <source>Chosen model: {0}.</source>
        <translation>Выбранная модель: {0}.</translation>
    </message>
    <message>
        <source>Shaping filter of the model {0}: {1}</source>
        <translation>Формирующий фильтр модели {0}: {1}</translation>
    </message>
    <message>
        <source>Autocorrelation: measured and simulated by the shaping filter</source>
        <translation>Автокорреляция: измеренная и смоделированная формирующим фильтром</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>смоделированная</translation>
    </message>
    <message>
        <source>PSD: measured and simulated by the shaping filter</source>
        <translation>СПМ: измеренная и смоделированная формирующим фильтром</translation>
    </message>
    <message>
        <source>Shaping filter and simulated noise</source>
        <translation>Формирующий фильтр и смоделированный шум</translation>
    </message>
    <message>
        <source>Overlapping Allan deviation with its confidence interval</source>
        <translation>Девиация Аллана с перекрытием и её доверительный интервал</translation>
    </message>
    <message>
        <source>interval, low</source>
        <translation>интервал, нижняя граница</translation>
    </message>
    <message>
        <source>interval, high</source>
        <translation>интервал, верхняя граница</translation>
    </message>
    <message>
        <source>τ, s</source>
        <translation>τ, с</translation>
    </message>
    <message>
        <source>σ(τ), V</source>
        <translation>σ(τ), В</translation>
    </message>
    <message>
        <source>Noise term</source>
        <translation>Составляющая шума</translation>
    </message>
    <message>
        <source>read at τ, s</source>
        <translation>снято при τ, с</translation>
    </message>
    <message>
        <source>In g</source>
        <translation>В g</translation>
    </message>
    <message>
        <source>The figures are also given in g: the volts divided by K = {0} V/g (local g = {1} m/s², no bias removed); the plots are in volts.</source>
        <translation>Величины даны также в g: вольты поделены на K = {0} В/g (местное g = {1} м/с², смещение не вычтено); графики — в вольтах.</translation>
    </message>
    <message>
        <source>upper bound</source>
        <translation>верхняя оценка</translation>
    </message>
    <message>
        <source>Noise terms read from the Allan deviation</source>
        <translation>Составляющие шума по девиации Аллана</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Параметр</translation>
    </message>
    <message>
        <source>Estimable</source>
        <translation>Оцениваемый</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>no</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>{0} positions; rank {1} of {2} columns; condition number {3}; residual RMS {4} V.</source>
        <translation>Положений: {0}; ранг {1} из {2} столбцов; число обусловленности {3}; СКЗ остатков {4} В.</translation>
    </message>
    <message>
        <source>Least squares: estimates</source>
        <translation>Метод наименьших квадратов: оценки</translation>
    </message>
    <message>
        <source>Not identifiable apart (they enter only together): {0}.</source>
        <translation>Не идентифицируются по отдельности (входят только вместе): {0}.</translation>
    </message>
    <message>
        <source>Estimable combination {0} = {1} {2}.</source>
        <translation>Оцениваемая комбинация {0} = {1} {2}.</translation>
    </message>
    <message>
        <source>Terms this plan would also identify: {0}.</source>
        <translation>Члены, которые этот план также идентифицировал бы: {0}.</translation>
    </message>
    <message>
        <source>Least squares: residuals by position</source>
        <translation>Метод наименьших квадратов: остатки по положениям</translation>
    </message>
    <message>
        <source>position</source>
        <translation>положение</translation>
    </message>
    <message>
        <source>Least squares and identifiability</source>
        <translation>Метод наименьших квадратов и идентифицируемость</translation>
    </message>
    <message>
        <source>Frequency, Hz</source>
        <translation>Частота, Гц</translation>
    </message>
    <message>
        <source>Amplitude, V</source>
        <translation>Амплитуда, В</translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation>Отношение</translation>
    </message>
    <message>
        <source>−3 dB frequency: {0} Hz (reference {1} Hz); the datasheet asks for at least {2} Hz: {3}.</source>
        <translation>Частота −3 дБ: {0} Гц (опорная {1} Гц); паспорт требует не менее {2} Гц: {3}.</translation>
    </message>
    <message>
        <source>Amplitude at each generator frequency</source>
        <translation>Амплитуда на каждой частоте генератора</translation>
    </message>
    <message>
        <source>Amplitude-frequency response</source>
        <translation>Амплитудно-частотная характеристика</translation>
    </message>
    <message>
        <source>ratio, dB</source>
        <translation>отношение, дБ</translation>
    </message>
    <message>
        <source>null signal {0}</source>
        <translation>нулевой сигнал {0}</translation>
    </message>
    <message>
        <source>noise standard deviation</source>
        <translation>СКО шума</translation>
    </message>
    <message>
        <source>at the output</source>
        <translation>на выходе</translation>
    </message>
    <message>
        <source>Scale factor {0} V/g, local g = {1} m/s².</source>
        <translation>Масштабный коэффициент {0} В/g, местное g = {1} м/с².</translation>
    </message>
    <message>
        <source>Conversion to m/s²</source>
        <translation>Пересчёт в м/с²</translation>
    </message>
    <message>
        <source>The results in units of acceleration</source>
        <translation>Результаты в единицах ускорения</translation>
    </message>
    <message>
        <source>Bandwidth f(−3 dB) ≥ 100 Hz</source>
        <translation>Полоса пропускания f(−3 дБ) ≥ 100 Гц</translation>
    </message>
    <message>
        <source>Against the datasheet</source>
        <translation>Сравнение с паспортом</translation>
    </message>
    <message>
        <source>Pass/fail against the datasheet</source>
        <translation>Соответствие паспорту</translation>
    </message>
    <message>
        <source>A verdict is “pass” only when the value is inside the limit by more than two standard uncertainties, “fail” when outside by as much.</source>
        <translation>Заключение «соответствует» даётся, только когда значение лежит внутри допуска с запасом более двух стандартных неопределённостей, «не соответствует» — когда оно настолько же вне допуска.</translation>
    </message>
    <message>
        <source>V</source>
        <extracomment>The symbols units are made of (SI symbols, and the manual&apos;s mg); g, °C and % are the same in every language the report speaks.</extracomment>
        <translation>В</translation>
    </message>
    <message>
        <source>mV</source>
        <translation>мВ</translation>
    </message>
    <message>
        <source>µV</source>
        <translation>мкВ</translation>
    </message>
    <message>
        <source>A</source>
        <translation>А</translation>
    </message>
    <message>
        <source>mA</source>
        <translation>мА</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Гц</translation>
    </message>
    <message>
        <source>s</source>
        <translation>с</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>мс</translation>
    </message>
    <message>
        <source>m</source>
        <translation>м</translation>
    </message>
    <message>
        <source>mg</source>
        <translation>мg</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>дБ</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>рад</translation>
    </message>
</context>
<context>
    <name>ResultText</name>
    <message>
        <source>Quantity</source>
        <translation>Величина</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значение</translation>
    </message>
    <message>
        <source>± 1σ</source>
        <translation>± 1σ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Единица</translation>
    </message>
    <message>
        <source>Verdict / 95 % interval</source>
        <translation>Вывод / интервал 95 %</translation>
    </message>
    <message>
        <source>not determined</source>
        <translation>не определено</translation>
    </message>
    <message>
        <source>U{0} (δ = {1:g}°)</source>
        <translation>U{0} (δ = {1:g}°)</translation>
    </message>
    <message>
        <source>bias K0/K1</source>
        <translation>смещение K0/K1</translation>
    </message>
    <message>
        <source>nonlinearity</source>
        <translation>нелинейность</translation>
    </message>
    <message>
        <source>% of full scale</source>
        <translation>% от полной шкалы</translation>
    </message>
    <message>
        <source>residual std</source>
        <translation>СКО остатков</translation>
    </message>
    <message>
        <source>hysteresis</source>
        <translation>гистерезис</translation>
    </message>
    <message>
        <source>not estimable</source>
        <translation>не оценивается</translation>
    </message>
    <message>
        <source>95 %: ± {0}</source>
        <translation>95 %: ± {0}</translation>
    </message>
    <message>
        <source>Δa − μ34·sin h (h = {0:g}°)</source>
        <translation>Δa − μ34·sin h (h = {0:g}°)</translation>
    </message>
    <message>
        <source>Factory method on positions 1–4: Ku = {0}; A0 = {1} ({2}); H = {3} ({4}).</source>
        <translation>Заводская методика по положениям 1–4: Ku = {0}; A0 = {1} ({2}); H = {3} ({4}).</translation>
    </message>
    <message>
        <source>Static characteristic, {0} positions: K1 = {1}; bias = {2}; nonlinearity {3} % of full scale.</source>
        <translation>Статическая характеристика, {0} положений: K1 = {1}; смещение = {2}; нелинейность {3} % от полной шкалы.</translation>
    </message>
    <message>
        <source>Full turn, {0} positions at h = {1:g}°: K1 = {2}; μ33 = {3}.</source>
        <translation>Полный оборот, {0} положений при h = {1:g}°: K1 = {2}; μ33 = {3}.</translation>
    </message>
    <message>
        <source>from the residuals</source>
        <translation>по остаткам</translation>
    </message>
    <message>
        <source>from the readings&apos; spread</source>
        <translation>по разбросу отсчётов</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>неизвестно</translation>
    </message>
    <message>
        <source>Least squares, {0} positions: rank {1} of {2} columns, condition number {3}; residual rms {4} mV; σ {5}.</source>
        <translation>Наименьшие квадраты, {0} положений: ранг {1} из {2} столбцов, число обусловленности {3}; СКЗ остатков {4} мВ; σ {5}.</translation>
    </message>
    <message>
        <source>{0} positions: rank {1} of {2} columns, condition number {3}, {4} to spare.</source>
        <translation>{0} положений: ранг {1} из {2} столбцов, число обусловленности {3}, лишних {4}.</translation>
    </message>
    <message>
        <source>Determined: {0}.</source>
        <translation>Определено: {0}.</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>ничего</translation>
    </message>
    <message>
        <source>Not determined: {0}.</source>
        <translation>Не определено: {0}.</translation>
    </message>
    <message>
        <source>The plan also identifies: {0}.</source>
        <translation>План также идентифицирует: {0}.</translation>
    </message>
    <message>
        <source>fitted, V</source>
        <translation>аппроксимированное, В</translation>
    </message>
    <message>
        <source>residual, mV</source>
        <translation>остаток, мВ</translation>
    </message>
    <message>
        <source>studentized</source>
        <translation>стьюдентизированный</translation>
    </message>
    <message>
        <source>outlier</source>
        <translation>выброс</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>a, g</source>
        <translation>a, g</translation>
    </message>
    <message>
        <source>visit</source>
        <translation>проход</translation>
    </message>
    <message>
        <source>position</source>
        <translation>положение</translation>
    </message>
    <message>
        <source>from U0 + Ku·a, mV</source>
        <translation>от U0 + Ku·a, мВ</translation>
    </message>
</context>
<context>
    <name>ResultView</name>
    <message>
        <source>Plots</source>
        <translation>Графики</translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation>Остатки</translation>
    </message>
    <message>
        <source>Correlations</source>
        <translation>Корреляции</translation>
    </message>
    <message>
        <source>Save picture…</source>
        <translation>Сохранить изображение…</translation>
    </message>
    <message>
        <source>Export parameters…</source>
        <translation>Экспортировать параметры…</translation>
    </message>
    <message>
        <source>Export residuals…</source>
        <translation>Экспортировать остатки…</translation>
    </message>
    <message>
        <source>No result yet: measure or load positions.</source>
        <translation>Результата ещё нет: измерьте или загрузите положения.</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Сохранить изображение</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Экспортировать таблицу</translation>
    </message>
</context>
<context>
    <name>SamplesTableModel</name>
    <message>
        <source>Time, s (first {0} samples)</source>
        <translation>Время, с (первые {0} отсчётов)</translation>
    </message>
    <message>
        <source>Time, s</source>
        <translation>Время, с</translation>
    </message>
</context>
<context>
    <name>Sequencer</name>
    <message>
        <source>A recording is going on already; stop it first.</source>
        <translation>Запись уже идёт; сначала остановите её.</translation>
    </message>
    <message>
        <source>The recording could not start.</source>
        <translation>Запись не удалось начать.</translation>
    </message>
</context>
<context>
    <name>Session</name>
    <message>
        <source>{file}: no analysis {id}</source>
        <translation>{file}: нет анализа {id}</translation>
    </message>
    <message>
        <source>{path}: that is a folder, not a session file</source>
        <translation>{path}: это папка, а не файл сеанса</translation>
    </message>
    <message>
        <source>{path}: no such session file</source>
        <translation>{path}: такого файла сеанса нет</translation>
    </message>
    <message>
        <source>{path}: not a readable Gyrosoft session file ({reason})</source>
        <translation>{path}: это не читаемый файл сеанса Gyrosoft ({reason})</translation>
    </message>
    <message>
        <source>{path}: cannot be opened: {reason}</source>
        <translation>{path}: не удаётся открыть: {reason}</translation>
    </message>
    <message>
        <source>{file} is on a network drive: it is written with a rollback journal instead of a write-ahead log, so only one program at a time should record into it</source>
        <translation>{file} находится на сетевом диске: он записывается с журналом отката вместо журнала упреждающей записи, поэтому записывать в него должна только одна программа одновременно</translation>
    </message>
    <message>
        <source>{path}: its schema version {version!r} is not a number</source>
        <translation>{path}: его версия схемы {version!r} не является числом</translation>
    </message>
    <message>
        <source>{path}: written by a newer Gyrosoft (schema {version}); this one reads up to {known}</source>
        <translation>{path}: записан более новым Gyrosoft (схема {version}); эта версия читает до {known}</translation>
    </message>
    <message>
        <source>{file}: {n} recordings are named {name!r}; give its number</source>
        <translation>{file}: {n} записей называются {name!r}; укажите номер</translation>
    </message>
    <message>
        <source>{file}: no recording {name!r} (there are: {names})</source>
        <translation>{file}: нет записи {name!r} (есть: {names})</translation>
    </message>
    <message>
        <source>{file}: recording {rid} is still being recorded</source>
        <translation>{file}: запись {rid} ещё идёт</translation>
    </message>
    <message>
        <source>{path}: cannot be written: {reason}</source>
        <translation>{path}: не удаётся записать: {reason}</translation>
    </message>
    <message>
        <source>{path}: that is this session&apos;s own file</source>
        <translation>{path}: это собственный файл этого сеанса</translation>
    </message>
    <message>
        <source>{path}: another program is recording into it; choose another name</source>
        <translation>{path}: в него записывает другая программа; выберите другое имя</translation>
    </message>
    <message>
        <source>{path}: an empty file, not a Gyrosoft session file</source>
        <translation>{path}: пустой файл, а не файл сеанса Gyrosoft</translation>
    </message>
    <message>
        <source>{path}: not a Gyrosoft session file</source>
        <translation>{path}: это не файл сеанса Gyrosoft</translation>
    </message>
    <message>
        <source>{path}: an SQLite file, but not a Gyrosoft session</source>
        <translation>{path}: файл SQLite, но не сеанс Gyrosoft</translation>
    </message>
    <message>
        <source>{path}: cannot be created: {reason}</source>
        <translation>{path}: не удаётся создать: {reason}</translation>
    </message>
    <message>
        <source>{file}: no recording {rid}</source>
        <translation>{file}: нет записи {rid}</translation>
    </message>
    <message>
        <source>{file}: the result could not be stored ({reason})</source>
        <translation>{file}: результат не удалось сохранить ({reason})</translation>
    </message>
    <message>
        <source>the disk is full ({text})</source>
        <extracomment>From version N to N + 1: the statements to run.</extracomment>
        <translation>диск заполнен ({text})</translation>
    </message>
    <message>
        <source>the file can no longer be written ({text})</source>
        <translation>в файл больше нельзя записывать ({text})</translation>
    </message>
    <message>
        <source>the disk could not be written: full or failing ({text})</source>
        <translation>не удалось записать на диск: он заполнен или неисправен ({text})</translation>
    </message>
</context>
<context>
    <name>SessionManager</name>
    <message>
        <source>Could not reopen the last session ({0}); working in the scratch session.</source>
        <translation>Не удалось снова открыть последний сеанс ({0}); работа в черновом сеансе.</translation>
    </message>
    <message>
        <source>Recordings recovered</source>
        <translation>Записи восстановлены</translation>
    </message>
    <message>
        <source>{0} recording(s) in {1} were left unfinished when Gyrosoft ended unexpectedly. Everything written up to the last second before that is kept; they are marked “recovered after a crash”.</source>
        <translation>{0} запис(ей) в {1} остались незавершёнными, когда Gyrosoft неожиданно завершился. Всё, что записано до последней секунды перед этим, сохранено; они отмечены «восстановлена после сбоя».</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Открыть сеанс</translation>
    </message>
    <message>
        <source>Gyrosoft sessions (*.gyro)</source>
        <translation>Сеансы Gyrosoft (*.gyro)</translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>Не удаётся открыть сеанс</translation>
    </message>
    <message>
        <source>Save session as</source>
        <translation>Сохранить сеанс как</translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation>Не удаётся сохранить сеанс</translation>
    </message>
    <message>
        <source>Import a table</source>
        <translation>Импортировать таблицу</translation>
    </message>
    <message>
        <source>Tables (*.txt *.tsv *.csv *.xlsx *.xls);;All files (*)</source>
        <translation>Таблицы (*.txt *.tsv *.csv *.xlsx *.xls);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Частота дискретизации</translation>
    </message>
    <message>
        <source>{0} does not say how fast it was sampled.
Samples per second per channel:</source>
        <translation>{0} не указывает, с какой частотой он дискретизирован.
Отсчётов в секунду на канал:</translation>
    </message>
    <message>
        <source>Cannot import</source>
        <translation>Не удаётся импортировать</translation>
    </message>
</context>
<context>
    <name>Settings</name>
    <message>
        <source>{field}: expected a number, got {raw!r}</source>
        <extracomment>ADC input ranges offered in the settings dialog (volts at the ADC input, before the gain).</extracomment>
        <translation>{field}: ожидалось число, получено {raw!r}</translation>
    </message>
    <message>
        <source>Step must be from 1 to {max:g} ms (got {value}).</source>
        <translation>Шаг должен быть от 1 до {max:g} мс (получено {value}).</translation>
    </message>
    <message>
        <source>Points must be a whole number from 1 to {max} (got {value}).</source>
        <translation>Точки должны быть целым числом от 1 до {max} (получено {value}).</translation>
    </message>
    <message>
        <source>Step/Points gives a sample period of {period:.3g} µs; the shortest is {min:g} µs ({rate:g} samples/s per channel).</source>
        <translation>Шаг/Точки дают период дискретизации {period:.3g} мкс; наименьший — {min:g} мкс ({rate:g} отсчётов/с на канал).</translation>
    </message>
    <message>
        <source>Channels must be from 1 to {max} (got {value}).</source>
        <translation>Каналов должно быть от 1 до {max} (получено {value}).</translation>
    </message>
    <message>
        <source>Gain must be from {min:g} to {max:g} (got {value}).</source>
        <translation>Коэффициент усиления должен быть от {min:g} до {max:g} (получено {value}).</translation>
    </message>
    <message>
        <source>Input range ends must be within ±{max:g} V (got {value}).</source>
        <translation>Границы входного диапазона должны быть в пределах ±{max:g} В (получено {value}).</translation>
    </message>
    <message>
        <source>The input range&apos;s upper end ({vmax} V) must be above its lower end ({vmin} V).</source>
        <translation>Верхняя граница входного диапазона ({vmax} В) должна быть выше нижней ({vmin} В).</translation>
    </message>
    <message>
        <source>The input range ({vmin} V to {vmax} V) must be at least {min:g} V wide.</source>
        <translation>Входной диапазон (от {vmin} В до {vmax} В) должен быть шириной не менее {min:g} В.</translation>
    </message>
    <message>
        <source>Recording length must be from 0 (until Stop) to {max:g} s (got {value}).</source>
        <translation>Длительность записи должна быть от 0 (до Стоп) до {max:g} с (получено {value}).</translation>
    </message>
    <message>
        <source>Recording length {value:g} s is shorter than one sample period ({period:g} s).</source>
        <translation>Длительность записи {value:g} с короче одного периода дискретизации ({period:g} с).</translation>
    </message>
    <message>
        <source>Cannot read settings file {path}: {reason}; using defaults.</source>
        <translation>Не удаётся прочитать файл параметров {path}: {reason}; используются значения по умолчанию.</translation>
    </message>
    <message>
        <source>Settings file {path} is damaged ({reason}) and cannot be set aside ({why}); using defaults.</source>
        <translation>Файл настроек {path} повреждён ({reason}), и его не удаётся отложить ({why}); используются значения по умолчанию.</translation>
    </message>
    <message>
        <source>Settings file {path} is damaged ({reason}); kept it as {kept}, using defaults.</source>
        <translation>Файл параметров {path} повреждён ({reason}); он сохранён как {kept}, используются значения по умолчанию.</translation>
    </message>
    <message>
        <source>Settings not saved to {path}: {reason}.</source>
        <translation>Настройки не сохранены в {path}: {reason}.</translation>
    </message>
    <message>
        <source>Stored acquisition settings are unusable ({reason}); using defaults.</source>
        <translation>Сохранённые параметры сбора данных непригодны ({reason}); используются значения по умолчанию.</translation>
    </message>
    <message>
        <source>Stored acquisition settings are invalid ({reason}); using defaults.</source>
        <translation>Сохранённые параметры сбора данных недопустимы ({reason}); используются значения по умолчанию.</translation>
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <source>Acquisition settings</source>
        <translation>Параметры сбора данных</translation>
    </message>
    <message>
        <source>{0:g} … {1:g} V</source>
        <translation>{0:g} … {1:g} В</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Свой</translation>
    </message>
    <message>
        <source>Step, ms:</source>
        <translation>Шаг, мс:</translation>
    </message>
    <message>
        <source>Points per step:</source>
        <translation>Точек на шаг:</translation>
    </message>
    <message>
        <source>Sampling:</source>
        <translation>Дискретизация:</translation>
    </message>
    <message>
        <source>Channels:</source>
        <translation>Каналы:</translation>
    </message>
    <message>
        <source>Gain:</source>
        <translation>Коэффициент усиления:</translation>
    </message>
    <message>
        <source>V</source>
        <translation>В</translation>
    </message>
    <message>
        <source>ADC input range:</source>
        <translation>Входной диапазон АЦП:</translation>
    </message>
    <message>
        <source>Recording length, s:</source>
        <translation>Длительность записи, с:</translation>
    </message>
    <message>
        <source>0 records until Stop. The gain is divided out: values are sensor volts. A replayed file brings its own channels and rate, and plays to its end.</source>
        <translation>0 — запись до Стоп. Усиление исключается: значения — это вольты датчика. Воспроизводимый файл имеет свои каналы и частоту и играет до конца.</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Устройство</translation>
    </message>
    <message>
        <source>Sampling</source>
        <translation>Дискретизация</translation>
    </message>
    <message>
        <source>A replayed file brings its own channels and rate, and plays to its end.</source>
        <extracomment>What a replayed file decides itself (disabled while Replay is chosen).</extracomment>
        <translation>Воспроизводимый файл имеет свои каналы и частоту и играет до конца.</translation>
    </message>
    <message>
        <source>a whole number</source>
        <translation>целое число</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>число</translation>
    </message>
    <message>
        <source>“{0}” is not {1}.</source>
        <translation>«{0}» — не {1}.</translation>
    </message>
    <message>
        <source>Enter {0}.</source>
        <translation>Введите {0}.</translation>
    </message>
    <message>
        <source>As recorded in the file</source>
        <translation>Как записано в файле</translation>
    </message>
    <message>
        <source>{0} samples/s per channel, one every {1}; {2} samples/s in all</source>
        <translation>{0} отсчётов/с на канал, один каждые {1}; всего {2} отсчётов/с</translation>
    </message>
</context>
<context>
    <name>SimulationView</name>
    <message>
        <source>Simulate again</source>
        <translation>Смоделировать снова</translation>
    </message>
    <message>
        <source>Measured and simulated (task 14)</source>
        <translation>Измеренный и смоделированный (задание 14)</translation>
    </message>
    <message>
        <source>time from the first sample, s</source>
        <translation>время от первого отсчёта, с</translation>
    </message>
    <message>
        <source>signal − mean, V</source>
        <translation>сигнал − среднее, В</translation>
    </message>
    <message>
        <source>Their ACFs</source>
        <translation>Их АКФ</translation>
    </message>
    <message>
        <source>lag, s</source>
        <translation>сдвиг, с</translation>
    </message>
    <message>
        <source>K(τ), V²</source>
        <translation>K(τ), В²</translation>
    </message>
    <message>
        <source>Their PSDs</source>
        <translation>Их СПМ</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>PSD, V²/Hz</source>
        <translation>СПМ, В²/Гц</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>измеренная</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>смоделированный</translation>
    </message>
    <message>
        <source>model (exact)</source>
        <translation>модель (точная)</translation>
    </message>
    <message>
        <source>model (expected Welch)</source>
        <translation>модель (ожидаемая оценка Уэлча)</translation>
    </message>
    <message>
        <source>Shaping filter: no model to shape.</source>
        <translation>Формирующий фильтр: нет модели для формирования.</translation>
    </message>
    <message>
        <source>no dynamics</source>
        <translation>без динамики</translation>
    </message>
    <message>
        <source>first order</source>
        <translation>первого порядка</translation>
    </message>
    <message>
        <source>second order</source>
        <translation>второго порядка</translation>
    </message>
    <message>
        <source>&lt;b&gt;Shaping filter of {0}: invalid.&lt;/b&gt; {1}</source>
        <translation>&lt;b&gt;Формирующий фильтр {0}: недопустим.&lt;/b&gt; {1}</translation>
    </message>
    <message>
        <source>no finite-order filter</source>
        <translation>нет фильтра конечного порядка</translation>
    </message>
    <message>
        <source>&lt;b&gt;Shaping filter of {0}&lt;/b&gt; ({1}; w(t) white noise of unit intensity):&lt;br&gt;{2}</source>
        <translation>&lt;b&gt;Формирующий фильтр {0}&lt;/b&gt; ({1}; w(t) — белый шум единичной интенсивности):&lt;br&gt;{2}</translation>
    </message>
    <message>
        <source>{0} samples simulated (seed {1}) by the exact discrete equivalent of the {2} filter; ACF and Welch PSD computed as the measured ones (biased ACF; {3}-sample frames).</source>
        <translation>{0} отсчётов смоделировано (seed {1}) точным дискретным эквивалентом фильтра {2}; АКФ и СПМ Уэлча вычислены так же, как для измеренных (смещённая АКФ; кадры по {3} отсчётов).</translation>
    </message>
    <message>
        <source>The first {0} samples of each.</source>
        <translation>Первые {0} отсчётов каждого.</translation>
    </message>
    <message>
        <source>The first {0} simulated samples (the measured recording is not available).</source>
        <translation>Первые {0} смоделированных отсчётов (измеренная запись недоступна).</translation>
    </message>
</context>
<context>
    <name>SpectrumView</name>
    <message>
        <source>Power spectral density (task 10)</source>
        <translation>Спектральная плотность мощности (задание 10)</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>PSD, V²/Hz</source>
        <translation>СПМ, В²/Гц</translation>
    </message>
    <message>
        <source>ASD, V/√Hz</source>
        <translation>АСП, В/√Гц</translation>
    </message>
    <message>
        <source>Welch</source>
        <translation>Уэлч</translation>
    </message>
    <message>
        <source>Periodogram</source>
        <translation>Периодограмма</translation>
    </message>
    <message>
        <source>periodogram</source>
        <translation>периодограмма</translation>
    </message>
    <message>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <source>live</source>
        <translation>в реальном времени</translation>
    </message>
    <message>
        <source>Amplitude spectral density: the square root of the one-sided PSD, in V/√Hz (for white noise the Allan deviation at τ = 1 s is ASD/√2).</source>
        <translation>Амплитудная спектральная плотность: квадратный корень из односторонней СПМ, в В/√Гц (для белого шума девиация Аллана при τ = 1 с равна АСП/√2).</translation>
    </message>
    <message>
        <source>One-sided power spectral density in V²/Hz on 0 … fs/2: its integral is the variance (the two-sided density is half of it on −fs/2 … fs/2).</source>
        <translation>Односторонняя спектральная плотность мощности в В²/Гц на 0 … fs/2: её интеграл — дисперсия (двусторонняя плотность — её половина на −fs/2 … fs/2).</translation>
    </message>
    <message>
        <source>No spectrum in this result (spectra were not asked for).</source>
        <translation>В этом результате нет спектра (спектры не запрашивали).</translation>
    </message>
    <message>
        <source>{0}, fitted (expected Welch estimate)</source>
        <translation>{0}, аппроксимированная (ожидаемая оценка Уэлча)</translation>
    </message>
    <message>
        <source>Welch: {0} frames of {1} samples ({2} window, {3} % overlap) from {4} of {5} samples in {6} gap-free segment(s); ν ≈ {7} degrees of freedom; resolution {8} Hz.</source>
        <translation>Уэлч: {0} кадров по {1} отсчётов (окно {2}, перекрытие {3} %) из {4} из {5} отсчётов в {6} участках без пропусков; ν ≈ {7} степеней свободы; разрешение {8} Гц.</translation>
    </message>
    <message>
        <source>Periodogram: left out for so long a record (Welch&apos;s stands).</source>
        <translation>Периодограмма: пропущена для такой длинной записи (оценка Уэлча остаётся).</translation>
    </message>
    <message>
        <source>Periodogram: {0} samples, pooled over {1} segment(s).</source>
        <translation>Периодограмма: {0} отсчётов, объединено по {1} участкам.</translation>
    </message>
    <message>
        <source>{0}: area {1} V², variance {2} V², ratio {3}</source>
        <translation>{0}: площадь {1} В², дисперсия {2} В², отношение {3}</translation>
    </message>
    <message>
        <source>Parseval check (area = variance): </source>
        <translation>Проверка Парсеваля (площадь = дисперсия): </translation>
    </message>
</context>
<context>
    <name>StatsView</name>
    <message>
        <source>Statistics (tasks 6–8)</source>
        <translation>Статистика (задания 6–8)</translation>
    </message>
    <message>
        <source>Histogram of the error (task 8)</source>
        <translation>Гистограмма ошибки (задание 8)</translation>
    </message>
    <message>
        <source>error (signal − mean), V</source>
        <translation>ошибка (сигнал − среднее), В</translation>
    </message>
    <message>
        <source>probability density, 1/V</source>
        <translation>плотность вероятности, 1/В</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>измеренная</translation>
    </message>
    <message>
        <source>normal density</source>
        <translation>нормальная плотность</translation>
    </message>
    <message>
        <source>value</source>
        <translation>значение</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Среднее</translation>
    </message>
    <message>
        <source>Standard deviation (N − 1)</source>
        <translation>Среднеквадратическое отклонение (N − 1)</translation>
    </message>
    <message>
        <source>RMS instability (N)</source>
        <translation>СКЗ нестабильности (N)</translation>
    </message>
    <message>
        <source>Minimum</source>
        <translation>Минимум</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Максимум</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Показатель</translation>
    </message>
    <message>
        <source>normal, mean 0, σ = {0} V</source>
        <translation>нормальное, среднее 0, σ = {0} В</translation>
    </message>
    <message>
        <source>All {0} samples of the span, {1} bins.</source>
        <translation>Все {0} отсчётов участка, {1} интервалов.</translation>
    </message>
    <message>
        <source>{0} samples from {1} s to {2} s at {3} S/s; {4} lost in gaps; {5} gap-free segment(s), the longest {6} samples.</source>
        <translation>{0} отсчётов от {1} с до {2} с при {3} отсч./с; {4} потеряно в пропусках; {5} участков без пропусков, самый длинный {6} отсчётов.</translation>
    </message>
    <message>
        <source>Normality: not tested (fewer than 20 samples).</source>
        <translation>Нормальность: не проверена (меньше 20 отсчётов).</translation>
    </message>
    <message>
        <source>not rejected at the {0} % level</source>
        <translation>не отвергается на уровне {0} %</translation>
    </message>
    <message>
        <source>rejected at the {0} % level</source>
        <translation>отвергается на уровне {0} %</translation>
    </message>
    <message>
        <source>Normality ({0}): statistic {1}, p = {2}: {3}; skewness {4}, excess kurtosis {5}. The test assumes independent samples: correlated noise and the ADC&apos;s steps make it reject more readily.</source>
        <translation>Нормальность ({0}): статистика {1}, p = {2}: {3}; асимметрия {4}, эксцесс {5}. Критерий предполагает независимые отсчёты: коррелированный шум и шаги АЦП заставляют его отвергать легче.</translation>
    </message>
    <message>
        <source>g, mg and m/s² need a scale factor: set the channel&apos;s unit to g (Channels…).</source>
        <translation>Для g, mg и м/с² нужен масштабный коэффициент: задайте единицу канала g (Каналы…).</translation>
    </message>
    <message>
        <source>In g with K = {0} V/g and local g = {1} m/s² (no bias removed).</source>
        <translation>В g с K = {0} В/g и местным g = {1} м/с² (смещение не исключено).</translation>
    </message>
</context>
<context>
    <name>StatusFields</name>
    <message>
        <source>{0} S/s × {1} ch</source>
        <translation>{0} отсч./с × {1} кан.</translation>
    </message>
    <message>
        <source>Recorded: {0}</source>
        <translation>Записано: {0}</translation>
    </message>
    <message>
        <source>Lost: {0}</source>
        <translation>Потеряно: {0}</translation>
    </message>
    <message>
        <source>ch {0}: {1}</source>
        <translation>кан. {0}: {1}</translation>
    </message>
    <message>
        <source>Clipped: {0}</source>
        <translation>Ограничено: {0}</translation>
    </message>
    <message>
        <source>Codes at the ends of the ADC range: lower the gain or widen the range.</source>
        <translation>Коды на краях диапазона АЦП: уменьшите усиление или расширьте диапазон.</translation>
    </message>
    <message>
        <source>Frames {0} · CRC errors {1} · bytes dropped {2} · lines skipped {3}</source>
        <translation>Кадры {0} · ошибки CRC {1} · отброшено байтов {2} · пропущено строк {3}</translation>
    </message>
    <message>
        <source> · values between codes {0}</source>
        <translation> · значений между кодами {0}</translation>
    </message>
</context>
<context>
    <name>StillSource</name>
    <message>
        <source>The angles of each still segment in order, one a line: h δ
0 0
0 180</source>
        <translation>Углы каждого неподвижного участка по порядку, один на строку: h δ
0 0
0 180</translation>
    </message>
    <message>
        <source>Find the still segments</source>
        <translation>Найти неподвижные участки</translation>
    </message>
    <message>
        <source>Recording:</source>
        <translation>Запись:</translation>
    </message>
    <message>
        <source>Angles:</source>
        <translation>Углы:</translation>
    </message>
    <message>
        <source>Settle after a change:</source>
        <translation>Установление после смены:</translation>
    </message>
</context>
<context>
    <name>TablePanel</name>
    <message>
        <source>Export…</source>
        <translation>Экспорт…</translation>
    </message>
    <message>
        <source>Export the table as CSV</source>
        <translation>Экспортировать таблицу как CSV</translation>
    </message>
    <message>
        <source>Export table</source>
        <translation>Экспортировать таблицу</translation>
    </message>
    <message>
        <source>CSV table (*.csv)</source>
        <translation>Таблица CSV (*.csv)</translation>
    </message>
    <message>
        <source>Could not write {0}: {1}</source>
        <translation>Не удалось записать {0}: {1}</translation>
    </message>
</context>
<context>
    <name>TaskRecorder</name>
    <message>
        <source>A recording is being made: stop it first.</source>
        <extracomment>The task&apos;s run ended: the recording made (the window shows it now). It failed or could not start: the sentence why.</extracomment>
        <translation>Идёт запись: сначала остановите её.</translation>
    </message>
    <message>
        <source>The recording could not be started (see the window&apos;s message).</source>
        <translation>Запись не удалось начать (см. сообщение в окне).</translation>
    </message>
    <message>
        <source>The task&apos;s recording holds no samples.</source>
        <translation>Запись для задания не содержит отсчётов.</translation>
    </message>
</context>
</TS>
