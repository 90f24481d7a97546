<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="uk_UA">
<context>
    <name>AcquisitionTab</name>
    <message>
        <source>Summing {0} samples…</source>
        <extracomment>The span the readout describes changed (seconds; None: nothing shown).</extracomment>
        <translation>Підсумовування {0} відліків…</translation>
    </message>
    <message>
        <source>restart</source>
        <translation>перезапуск</translation>
    </message>
    <message>
        <source>gap: {0} lost</source>
        <translation>пропуск: втрачено {0}</translation>
    </message>
</context>
<context>
    <name>AllanView</name>
    <message>
        <source>Allan deviation (overlapping)</source>
        <translation>Девіація Аллана (з перекриттям)</translation>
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
        <translation>довірчий інтервал</translation>
    </message>
    <message>
        <source>σ(τ)</source>
        <translation>σ(τ)</translation>
    </message>
    <message>
        <source>Noise terms read off (IEEE 952)</source>
        <translation>Складові шуму (IEEE 952)</translation>
    </message>
    <message>
        <source>Allan deviation values</source>
        <translation>Значення девіації Аллана</translation>
    </message>
    <message>
        <source>No Allan deviation in this result (it was not asked for).</source>
        <translation>У цьому результаті немає девіації Аллана (її не замовляли).</translation>
    </message>
    <message>
        <source>{0} % confidence interval</source>
        <translation>Довірчий інтервал {0} %</translation>
    </message>
    <message>
        <source>{0} of {1} samples in {2} gap-free run(s) (no difference spans a gap); {3} τ; intervals from the equivalent degrees of freedom of NIST SP 1065 for the noise type found at each τ.</source>
        <translation>{0} з {1} відліків у {2} відрізках без пропусків (жодна різниця не перетинає пропуск); {3} τ; інтервали — за еквівалентними ступенями вільності NIST SP 1065 для типу шуму, знайденого при кожному τ.</translation>
    </message>
    <message>
        <source>octave</source>
        <translation>октавні</translation>
    </message>
    <message>
        <source>dense</source>
        <translation>щільні</translation>
    </message>
    <message>
        <source>quantisation Q</source>
        <translation>квантування Q</translation>
    </message>
    <message>
        <source>velocity random walk N</source>
        <translation>випадкове блукання швидкості N</translation>
    </message>
    <message>
        <source>bias instability B</source>
        <translation>нестабільність зміщення B</translation>
    </message>
    <message>
        <source>acceleration random walk K</source>
        <translation>випадкове блукання прискорення K</translation>
    </message>
    <message>
        <source>quantisation noise</source>
        <translation>шум квантування</translation>
    </message>
    <message>
        <source>velocity random walk</source>
        <translation>випадкове блукання швидкості</translation>
    </message>
    <message>
        <source>bias instability</source>
        <translation>нестабільність зміщення</translation>
    </message>
    <message>
        <source>acceleration random walk</source>
        <translation>випадкове блукання прискорення</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Складова</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значення</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Одиниця</translation>
    </message>
    <message>
        <source>in {0}</source>
        <translation>в {0}</translation>
    </message>
    <message>
        <source>Slope</source>
        <translation>Нахил</translation>
    </message>
    <message>
        <source>Read at τ, s</source>
        <translation>Зчитано при τ, с</translation>
    </message>
    <message>
        <source>From τ, s</source>
        <translation>Від τ, с</translation>
    </message>
    <message>
        <source>To τ, s</source>
        <translation>До τ, с</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Точок</translation>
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
        <translation>нижня, В</translation>
    </message>
    <message>
        <source>high, V</source>
        <translation>верхня, В</translation>
    </message>
    <message>
        <source>EDF</source>
        <translation>ЕСС</translation>
    </message>
    <message>
        <source>noise α</source>
        <translation>шум α</translation>
    </message>
    <message>
        <source>differences</source>
        <translation>різниць</translation>
    </message>
</context>
<context>
    <name>AxesDialog</name>
    <message>
        <source>Axes</source>
        <translation>Осі</translation>
    </message>
    <message>
        <source>All data</source>
        <translation>Усі дані</translation>
    </message>
    <message>
        <source>Follow the latest</source>
        <translation>Стежити за останніми</translation>
    </message>
    <message>
        <source>Fixed, from</source>
        <translation>Фіксована, від</translation>
    </message>
    <message>
        <source>Scale automatically</source>
        <translation>Масштабувати автоматично</translation>
    </message>
    <message>
        <source>Time axis</source>
        <translation>Вісь часу</translation>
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
        <translation>Вісь значень</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Від</translation>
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
        <translation>Стежити</translation>
    </message>
    <message>
        <source>The time window must be longer than 0 s.</source>
        <translation>Вікно часу має бути довшим за 0 с.</translation>
    </message>
    <message>
        <source>Time from</source>
        <translation>Час від</translation>
    </message>
    <message>
        <source>Time to</source>
        <translation>Час до</translation>
    </message>
    <message>
        <source>The time axis must end after it begins.</source>
        <translation>Вісь часу має закінчуватися після початку.</translation>
    </message>
    <message>
        <source>Value from</source>
        <translation>Значення від</translation>
    </message>
    <message>
        <source>Value to</source>
        <translation>Значення до</translation>
    </message>
    <message>
        <source>The value axis must end above where it begins.</source>
        <translation>Вісь значень має закінчуватися вище за свій початок.</translation>
    </message>
</context>
<context>
    <name>BandwidthFigure</name>
    <message>
        <source>Dashed: the ratio 1/√2 and the required frequency; solid: the −3 dB frequency found.</source>
        <translation>Штрихові: відношення 1/√2 і потрібна частота; суцільна: знайдена частота −3 дБ.</translation>
    </message>
    <message>
        <source>Amplitude against frequency</source>
        <translation>Амплітуда залежно від частоти</translation>
    </message>
    <message>
        <source>Frequency, Hz</source>
        <translation>Частота, Гц</translation>
    </message>
    <message>
        <source>Ratio to the reference</source>
        <translation>Відношення до опорної</translation>
    </message>
</context>
<context>
    <name>BandwidthPage</name>
    <message>
        <source>Record at each generator frequency</source>
        <translation>Записати на кожній частоті генератора</translation>
    </message>
    <message>
        <source>The session&apos;s recordings</source>
        <translation>Записи сеансу</translation>
    </message>
    <message>
        <source>A CSV of f_Hz, amplitude_V</source>
        <translation>CSV з f_Hz, amplitude_V</translation>
    </message>
    <message>
        <source>Generator frequencies in Hz, in the order they are set</source>
        <translation>Частоти генератора в Гц, у порядку встановлення</translation>
    </message>
    <message>
        <source>The simulator&apos;s generator; on the bench, set it on the generator</source>
        <translation>Генератор симулятора; на стенді встановіть частоту на генераторі</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Пуск</translation>
    </message>
    <message>
        <source>Frequencies (Hz):</source>
        <translation>Частоти (Гц):</translation>
    </message>
    <message>
        <source>Amplitude:</source>
        <translation>Амплітуда:</translation>
    </message>
    <message>
        <source>Length at each frequency:</source>
        <translation>Тривалість на кожній частоті:</translation>
    </message>
    <message>
        <source>Fit the sines</source>
        <translation>Апроксимувати синусоїди</translation>
    </message>
    <message>
        <source>Recordings that say their generator frequency: a generator event, f_Hz=… in the notes, or a name such as “50 Hz”.</source>
        <translation>Записи, що вказують частоту генератора: подія генератора, f_Hz=… у примітках або назва на кшталт «50 Гц».</translation>
    </message>
    <message>
        <source>Open a CSV of f_Hz, amplitude_V…</source>
        <translation>Відкрити CSV з f_Hz, amplitude_V…</translation>
    </message>
    <message>
        <source>Left out after the generator changes inside a recording</source>
        <translation>Відкидається після зміни частоти генератора всередині запису</translation>
    </message>
    <message>
        <source>Amplitudes</source>
        <translation>Амплітуди</translation>
    </message>
    <message>
        <source>From:</source>
        <translation>Джерело:</translation>
    </message>
    <message>
        <source>Channel:</source>
        <translation>Канал:</translation>
    </message>
    <message>
        <source>Settle after a change:</source>
        <translation>Усталення після зміни:</translation>
    </message>
    <message>
        <source>Reference:</source>
        <translation>Опорна:</translation>
    </message>
    <message>
        <source>Required −3 dB:</source>
        <translation>Потрібна −3 дБ:</translation>
    </message>
    <message>
        <source>Nothing to set: start the check.</source>
        <translation>Нічого встановлювати: почніть перевірку.</translation>
    </message>
    <message>
        <source>Save picture…</source>
        <translation>Зберегти зображення…</translation>
    </message>
    <message>
        <source>Export table…</source>
        <translation>Експортувати таблицю…</translation>
    </message>
    <message>
        <source>Kept:</source>
        <translation>Збережено:</translation>
    </message>
    <message>
        <source>No frequency check yet.</source>
        <translation>Частотної перевірки ще немає.</translation>
    </message>
    <message>
        <source>Give at least two frequencies in Hz, separated by commas: “20, 50, 100”.</source>
        <translation>Задайте щонайменше дві частоти в Гц через кому: «20, 50, 100».</translation>
    </message>
    <message>
        <source>Sample rate {0:g} S/s (Settings: Step and Points).</source>
        <translation>Частота дискретизації {0:g} відл./с (Параметри: Крок і Точки).</translation>
    </message>
    <message>
        <source>It cannot show {0:g} Hz: raise it above {1:g} S/s.</source>
        <translation>Вона не може показати {0:g} Гц: підніміть її вище {1:g} відл./с.</translation>
    </message>
    <message>
        <source>A recording is going on: stop it before starting the check.</source>
        <translation>Іде запис: зупиніть його, перш ніж почати перевірку.</translation>
    </message>
    <message>
        <source>Frequency {0} of {1}</source>
        <translation>Частота {0} з {1}</translation>
    </message>
    <message>
        <source>Set the generator to this frequency, then press Enter.</source>
        <translation>Встановіть генератор на цю частоту, потім натисніть Enter.</translation>
    </message>
    <message>
        <source>The simulator&apos;s generator is set by the program.</source>
        <translation>Генератор симулятора встановлює програма.</translation>
    </message>
    <message>
        <source>f = {0:g} Hz</source>
        <translation>f = {0:g} Гц</translation>
    </message>
    <message>
        <source>Recording {0:g} s…</source>
        <translation>Запис {0:g} с…</translation>
    </message>
    <message>
        <source>Every frequency is recorded.</source>
        <translation>Усі частоти записано.</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Готово</translation>
    </message>
    <message>
        <source>Check stopped ({0}).</source>
        <translation>Перевірку зупинено ({0}).</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>зупинено</translation>
    </message>
    <message>
        <source>Fitting the sines…</source>
        <translation>Апроксимація синусоїд…</translation>
    </message>
    <message>
        <source>−3 dB at {0:.1f} Hz: {1} (required ≥ {2:g} Hz)</source>
        <translation>−3 дБ на {0:.1f} Гц: {1} (потрібно ≥ {2:g} Гц)</translation>
    </message>
    <message>
        <source>Above {0:g} Hz, the highest measured: {1} (required ≥ {2:g} Hz)</source>
        <translation>Вище {0:g} Гц, найвищої виміряної: {1} (потрібно ≥ {2:g} Гц)</translation>
    </message>
    <message>
        <source>f, Hz</source>
        <translation>f, Гц</translation>
    </message>
    <message>
        <source>fitted f, Hz</source>
        <translation>апроксимована f, Гц</translation>
    </message>
    <message>
        <source>amplitude, V</source>
        <translation>амплітуда, В</translation>
    </message>
    <message>
        <source>ratio</source>
        <translation>відношення</translation>
    </message>
    <message>
        <source>phase, °</source>
        <translation>фаза, °</translation>
    </message>
    <message>
        <source>source</source>
        <translation>джерело</translation>
    </message>
    <message>
        <source>Frequency check — {0:%Y-%m-%d %H:%M}</source>
        <translation>Частотна перевірка — {0:%Y-%m-%d %H:%M}</translation>
    </message>
    <message>
        <source>Kept in the session as “{0}”.</source>
        <translation>Збережено в сеансі як «{0}».</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Зберегти зображення</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Експортувати таблицю</translation>
    </message>
</context>
<context>
    <name>Calibration</name>
    <message>
        <source>This calibration leaves the bias Δa undetermined, so it gives no offset to apply; calibrate with positions at two tilts h.</source>
        <translation>Ця калібровка не визначає зміщення Δa, тож не дає поправки нуля; калібруйте з положеннями при двох нахилах h.</translation>
    </message>
    <message>
        <source>The scale factor is zero or not a number.</source>
        <translation>Масштабний коефіцієнт дорівнює нулю або не є числом.</translation>
    </message>
    <message>
        <source>{f:g} Hz cannot be measured at {rate:g} samples/s: the frequency must be below half the sample rate.</source>
        <translation>{f:g} Гц не можна виміряти при {rate:g} відл./с: частота має бути нижчою за половину частоти дискретизації.</translation>
    </message>
    <message>
        <source>The recording at {f:g} Hz holds fewer than {cycles} cycles of the sine.</source>
        <translation>Запис на {f:g} Гц містить менше ніж {cycles} періодів синусоїди.</translation>
    </message>
    <message>
        <source>The frequency check needs amplitudes at two frequencies at least (got {n}).</source>
        <translation>Частотній перевірці потрібні амплітуди щонайменше на двох частотах (отримано {n}).</translation>
    </message>
    <message>
        <source>Two recordings are at the same frequency; keep one of them.</source>
        <translation>Два записи мають однакову частоту; залиште один із них.</translation>
    </message>
    <message>
        <source>Frequencies and amplitudes must be positive numbers.</source>
        <translation>Частоти й амплітуди мають бути додатними числами.</translation>
    </message>
    <message>
        <source>No amplitude at {ref:g} Hz: ratios are to the lowest frequency, {low:g} Hz.</source>
        <translation>Немає амплітуди на {ref:g} Гц: відношення взято до найнижчої частоти, {low:g} Гц.</translation>
    </message>
    <message>
        <source>The amplitude did not fall by 3 dB up to {high:g} Hz: the −3 dB frequency is higher.</source>
        <translation>Амплітуда не впала на 3 дБ до {high:g} Гц: частота −3 дБ вища.</translation>
    </message>
    <message>
        <source>Position {number} has no readings.</source>
        <extracomment>(h, δ) of positions 1–4</extracomment>
        <translation>Положення {number} не має відліків.</translation>
    </message>
    <message>
        <source>A reading is not a finite number.</source>
        <translation>Відлік не є скінченним числом.</translation>
    </message>
    <message>
        <source>Positions 1 and 2 read the same: the scale factor is zero.</source>
        <translation>Положення 1 і 2 дають однакові відліки: масштабний коефіцієнт дорівнює нулю.</translation>
    </message>
    <message>
        <source>Positions {positions} have a single reading: no spread, so no uncertainties.</source>
        <translation>Положення {positions} мають по одному відліку: розкиду немає, тож немає й невизначеностей.</translation>
    </message>
    <message>
        <source>U1 is below U2: the sensor reads −g with its axis up (mounted or wired the other way round); Ku is negative.</source>
        <translation>U1 менше за U2: датчик показує −g віссю чутливості вгору (встановлений або підключений навпаки); Ku від&apos;ємний.</translation>
    </message>
    <message>
        <source>The Fourier reduction needs a full turn in equal steps: {n} positions should be {step:g}° apart.</source>
        <translation>Фур&apos;є-обробці потрібен повний оберт рівними кроками: {n} положень мають бути через {step:g}°.</translation>
    </message>
    <message>
        <source>The Fourier reduction needs at least {needed} positions of a full turn (got {n}).</source>
        <translation>Фур&apos;є-обробці потрібно щонайменше {needed} положень повного оберту (отримано {n}).</translation>
    </message>
    <message>
        <source>At h = 90° turning the table does not change the input.</source>
        <translation>При h = 90° поворот стола не змінює вхідної дії.</translation>
    </message>
    <message>
        <source>The output does not follow the turn: K1 is zero.</source>
        <translation>Вихід не відстежує поворот: K1 дорівнює нулю.</translation>
    </message>
    <message>
        <source>At h = {h:g}° the constant input sin h on the y axis adds its own terms to the DC coefficient (and Kzy·sin h to the first harmonic).</source>
        <translation>При h = {h:g}° стала вхідна дія sin h по осі y додає власні члени до сталого коефіцієнта (і Kzy·sin h до першої гармоніки).</translation>
    </message>
    <message>
        <source>One turn gives K0 + (K2 + Kxx)·c²/2 and K2 − Kxx, not K0, K2 and Kxx apart.</source>
        <translation>Один оберт дає K0 + (K2 + Kxx)·c²/2 і K2 − Kxx, а не K0, K2 і Kxx окремо.</translation>
    </message>
    <message>
        <source>Least squares needs positions, each with h, δ and a reading.</source>
        <translation>Методу найменших квадратів потрібні положення, кожне з h, δ і відліком.</translation>
    </message>
    <message>
        <source>The nominal scale factor must be a non-zero number.</source>
        <translation>Номінальний масштабний коефіцієнт має бути ненульовим числом.</translation>
    </message>
    <message>
        <source>These positions do not determine the scale factor K (cos δ cos h does not vary independently of the other columns); no parameter can be given.</source>
        <translation>Ці положення не визначають масштабний коефіцієнт K (cos δ cos h не змінюється незалежно від інших стовпців); жоден параметр не можна дати.</translation>
    </message>
    <message>
        <source>The residuals scatter {ratio:.1f} times more than the readings do: the model misses something (angle errors, terms not modelled, a disturbed position).</source>
        <translation>Залишки розкидані в {ratio:.1f} раза більше, ніж відліки: модель щось пропускає (похибки кутів, незмодельовані члени, порушене положення).</translation>
    </message>
    <message>
        <source>Uncertainties come from the readings&apos; spread, as no position is to spare.</source>
        <translation>Невизначеності взято з розкиду відліків, бо зайвих положень немає.</translation>
    </message>
    <message>
        <source>Positions at (h, δ) = {positions} stand out from the fit (externally studentized residual beyond the 5 % Bonferroni limit): measure them again.</source>
        <translation>Положення (h, δ) = {positions} вибиваються з апроксимації (зовнішньо стьюдентизований залишок за межею Бонферроні 5 %): виміряйте їх знову.</translation>
    </message>
    <message>
        <source>Unknown model term {term} (known: {known}).</source>
        <extracomment>IEEE Std 1293 terms in the table&apos;s axes (input z, cross axes x and y), as functions of (a_z, a_x, a_y)</extracomment>
        <translation>Невідомий член моделі {term} (відомі: {known}).</translation>
    </message>
    <message>
        <source>The manual&apos;s first two columns are identical (cos δ cos h): Kz and Kz·δM enter only as K = Kz(1 + δM); no plan can determine them apart, only K.</source>
        <translation>Перші два стовпці посібника однакові (cos δ cos h): Kz і Kz·δM входять лише як K = Kz(1 + δM); жоден план не визначить їх окремо, лише K.</translation>
    </message>
    <message>
        <source>δM is given against the nominal scale factor: δM = K/Kz_nom − 1.</source>
        <translation>δM задано відносно номінального масштабного коефіцієнта: δM = K/Kz_nom − 1.</translation>
    </message>
    <message>
        <source>δM needs a nominal (passport) scale factor to compare K with; none was given.</source>
        <translation>Для δM потрібен номінальний (паспортний) масштабний коефіцієнт, з яким порівняти K; його не задано.</translation>
    </message>
    <message>
        <source>All positions are at h = 0°, where the −sin h column is zero: μ34 does not affect any reading and stays undetermined (Δa is determined). Add positions at a second tilt h.</source>
        <translation>Усі положення при h = 0°, де стовпець −sin h нульовий: μ34 не впливає на жоден відлік і лишається невизначеним (Δa визначено). Додайте положення при другому нахилі h.</translation>
    </message>
    <message>
        <source>All positions are at one tilt h = {h:g}°: the constant and −sin h columns are proportional, so Δa and μ34 are confounded (only Δa − μ34·sin h is determined). Add positions at a second tilt h.</source>
        <translation>Усі положення при одному нахилі h = {h:g}°: стовпці сталої і −sin h пропорційні, тож Δa і μ34 змішані (визначено лише Δa − μ34·sin h). Додайте положення при другому нахилі h.</translation>
    </message>
    <message>
        <source>{parameter} does not affect any reading at these positions.</source>
        <translation>{parameter} не впливає на жоден відлік у цих положеннях.</translation>
    </message>
    <message>
        <source>{parameters} cannot be told apart by these positions: they enter only together.</source>
        <translation>{parameters} не розрізнити за цими положеннями: вони входять лише разом.</translation>
    </message>
    <message>
        <source>K is not determined, so neither are Δa, μ33, μ34 and the other terms, which are ratios to it.</source>
        <translation>K не визначено, отже, не визначено й Δa, μ33, μ34 та інші члени, які є відношеннями до нього.</translation>
    </message>
    <message>
        <source>No position to spare (positions {n} ≤ rank {rank}): the fit passes through every reading and cannot check itself; add positions.</source>
        <translation>Зайвих положень немає (положень {n} ≤ рангу {rank}): апроксимація проходить через кожен відлік і не може себе перевірити; додайте положення.</translation>
    </message>
    <message>
        <source>A plan needs positions, each with its h and δ.</source>
        <translation>Планові потрібні положення, кожне з h і δ.</translation>
    </message>
    <message>
        <source>a_z² + a_x² + a_y² = 1 at every position: K2, Kxx, Kyy and Δa can never all be separated; leave one of the three terms out.</source>
        <translation>a_z² + a_x² + a_y² = 1 у кожному положенні: K2, Kxx, Kyy і Δa ніколи не розділити всі; вилучіть один із трьох членів.</translation>
    </message>
    <message>
        <source>The plan is ill-conditioned (condition number {cond:.3g}): the positions barely separate some parameters, whose uncertainties will be large.</source>
        <translation>План погано обумовлений (число обумовленості {cond:.3g}): положення ледве розділяють деякі параметри, їхні невизначеності будуть великими.</translation>
    </message>
    <message>
        <source>The step must divide {span:g}° into whole steps (got {step:g}°).</source>
        <translation>Крок має ділити {span:g}° на цілу кількість кроків (отримано {step:g}°).</translation>
    </message>
    <message>
        <source>A full turn needs at least {needed} steps (got {n}).</source>
        <translation>Повному оберту потрібно щонайменше {needed} кроків (отримано {n}).</translation>
    </message>
    <message>
        <source>The static characteristic needs at least 3 positions (got {n}).</source>
        <translation>Статичній характеристиці потрібно щонайменше 3 положення (отримано {n}).</translation>
    </message>
    <message>
        <source>All positions give the same input ({input:g} g): no characteristic to fit.</source>
        <translation>Усі положення дають однакову вхідну дію ({input:g} g): немає характеристики для апроксимації.</translation>
    </message>
    <message>
        <source>Only {distinct} distinct inputs: the line&apos;s residuals say little about nonlinearity.</source>
        <translation>Лише {distinct} різних вхідних дій: залишки прямої мало кажуть про нелінійність.</translation>
    </message>
    <message>
        <source>K2 needs at least {needed} distinct inputs and 4 positions; this plan has {distinct} and {n}.</source>
        <translation>Для K2 потрібно щонайменше {needed} різних вхідних дій і 4 положення; у цьому плані {distinct} і {n}.</translation>
    </message>
    <message>
        <source>Misalignment is not in this model: its share of each reading (−μ33·sin δ cos h − μ34·sin h) shows in the residuals, the nonlinearity and K2; the least-squares calibration separates it.</source>
        <translation>Неспіввісність не входить у цю модель: її частка в кожному відліку (−μ33·sin δ cos h − μ34·sin h) видна в залишках, нелінійності й K2; калібровка методом найменших квадратів її відокремлює.</translation>
    </message>
    <message>
        <source>Recording {name!r} does not say its generator frequency (no generator event, no f_Hz=… in its notes, its name not “50 Hz”): left out.</source>
        <translation>Запис {name!r} не вказує частоти генератора (немає події генератора, немає f_Hz=… у примітках, назва не «50 Гц»): відкинуто.</translation>
    </message>
    <message>
        <source>Recording {name!r}: {reason} Left out.</source>
        <translation>Запис {name!r}: {reason} Відкинуто.</translation>
    </message>
    <message>
        <source>It cannot be read ({reason}).</source>
        <translation>Його не вдається прочитати ({reason}).</translation>
    </message>
    <message>
        <source>The file is empty.</source>
        <translation>Файл порожній.</translation>
    </message>
    <message>
        <source>The header has no column {column} (the frequency table needs f_Hz, amplitude_V).</source>
        <translation>У заголовку немає стовпця {column} (таблиці частот потрібні f_Hz, amplitude_V).</translation>
    </message>
    <message>
        <source>Row {row}: f_Hz and amplitude_V must be numbers.</source>
        <translation>Рядок {row}: f_Hz і amplitude_V мають бути числами.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): codes clipped, left out.</source>
        <translation>Положення {number} (h = {h:g}°, δ = {delta:g}°): коди обмежено краєм діапазону, відкинуто.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): left out.</source>
        <translation>Положення {number} (h = {h:g}°, δ = {delta:g}°): відкинуто.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): {lost} samples were lost.</source>
        <translation>Положення {number} (h = {h:g}°, δ = {delta:g}°): втрачено {lost} відліків.</translation>
    </message>
    <message>
        <source>Position {number} (h = {h:g}°, δ = {delta:g}°): its spread is far above the others&apos;; measure it again.</source>
        <translation>Положення {number} (h = {h:g}°, δ = {delta:g}°): його розкид значно більший, ніж в інших; виміряйте його знову.</translation>
    </message>
    <message>
        <source>Too few positions: {n} usable, at least {needed} needed.</source>
        <translation>Замало положень: придатних {n}, потрібно щонайменше {needed}.</translation>
    </message>
    <message>
        <source>The factory method needs positions 1–4 (h = 0°; δ = 0°, 180°, 90°, 270°); missing: {missing}.</source>
        <translation>Заводській методиці потрібні положення 1–4 (h = 0°; δ = 0°, 180°, 90°, 270°); бракує: {missing}.</translation>
    </message>
    <message>
        <source>The Fourier reduction needs every position at one tilt h.</source>
        <translation>Фур&apos;є-обробці потрібні всі положення при одному нахилі h.</translation>
    </message>
    <message>
        <source>All positions are at the same angles: there is nothing to calibrate by.</source>
        <translation>Усі положення при однакових кутах: калібрувати нема за чим.</translation>
    </message>
    <message>
        <source>Line {line}: an angle is not a number.</source>
        <translation>Рядок {line}: кут не є числом.</translation>
    </message>
    <message>
        <source>Line {line}: the tilt h must be 0…90° (got {h:g}°).</source>
        <translation>Рядок {line}: нахил h має бути 0…90° (отримано {h:g}°).</translation>
    </message>
    <message>
        <source>Line {line}: expected two numbers, h and δ (got {text!r}).</source>
        <translation>Рядок {line}: очікувалося два числа, h і δ (отримано {text!r}).</translation>
    </message>
    <message>
        <source>The plan has no positions.</source>
        <translation>План не має положень.</translation>
    </message>
    <message>
        <source>The file is larger than {mb} MB.</source>
        <translation>Файл більший за {mb} МБ.</translation>
    </message>
    <message>
        <source>The header has no column {column} (a plan needs h_deg and delta_deg).</source>
        <translation>У заголовку немає стовпця {column} (планові потрібні h_deg і delta_deg).</translation>
    </message>
    <message>
        <source>Line {line}: h_deg and delta_deg must be numbers.</source>
        <translation>Рядок {line}: h_deg і delta_deg мають бути числами.</translation>
    </message>
    <message>
        <source>Recording {name!r} has no channel {channel}.</source>
        <translation>Запис {name!r} не має каналу {channel}.</translation>
    </message>
    <message>
        <source>Recording {name!r} says nothing of the head&apos;s angles (no head events, no h_deg=…, delta_deg=… in its name or notes): left out.</source>
        <translation>Запис {name!r} нічого не каже про кути головки (немає подій головки, немає h_deg=…, delta_deg=… у назві чи примітках): відкинуто.</translation>
    </message>
    <message>
        <source>Recording {name!r} is shorter than one measurement: left out.</source>
        <translation>Запис {name!r} коротший за одне вимірювання: відкинуто.</translation>
    </message>
    <message>
        <source>The header has no column {column} (a positions CSV needs h_deg, delta_deg, U_V).</source>
        <translation>У заголовку немає стовпця {column} (CSV положень потрібні h_deg, delta_deg, U_V).</translation>
    </message>
    <message>
        <source>Row {row}: {column} is not a number ({text!r}).</source>
        <translation>Рядок {row}: {column} не є числом ({text!r}).</translation>
    </message>
    <message>
        <source>The file has a header but no rows.</source>
        <translation>Файл має заголовок, але не має рядків.</translation>
    </message>
    <message>
        <source>Found {found} still segments in the recording, but {given} positions&apos; angles given.</source>
        <translation>У записі знайдено {found} нерухомих ділянок, але задано кути {given} положень.</translation>
    </message>
</context>
<context>
    <name>CalibrationFigure</name>
    <message>
        <source>Residuals: dashed ±2σ, outliers in red. Output: the positions and the fitted line.</source>
        <translation>Залишки: штрихові ±2σ, викиди червоним. Вихід: положення й апроксимувальна пряма.</translation>
    </message>
    <message>
        <source>Residuals per position</source>
        <translation>Залишки за положеннями</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Положення</translation>
    </message>
    <message>
        <source>Residual, mV</source>
        <translation>Залишок, мВ</translation>
    </message>
    <message>
        <source>Output against input</source>
        <translation>Вихід залежно від входу</translation>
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
        <translation>Положення й результати</translation>
    </message>
    <message>
        <source>Frequency check</source>
        <translation>Частотна перевірка</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Експортувати таблицю</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Зберегти зображення</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Зображення PNG (*.png);;Рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>not determined</source>
        <translation>не визначено</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>відповідає</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>не відповідає</translation>
    </message>
    <message>
        <source>inconclusive</source>
        <translation>невизначено</translation>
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
        <translation>Назва має містити від 1 до {0} символів.</translation>
    </message>
    <message>
        <source>The unit must be at most {0} characters.</source>
        <translation>Одиниця має містити не більше {0} символів.</translation>
    </message>
    <message>
        <source>The scale must be a number from 1e-12 to 1e12, not 0.</source>
        <translation>Масштаб має бути числом від 1e-12 до 1e12, не 0.</translation>
    </message>
    <message>
        <source>The offset must be a number within ±1e12.</source>
        <translation>Зсув має бути числом у межах ±1e12.</translation>
    </message>
    <message>
        <source>The range&apos;s top must be above its bottom.</source>
        <translation>Верх діапазону має бути вищим за низ.</translation>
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
        <translation>Канали</translation>
    </message>
    <message>
        <source>Shown</source>
        <translation>Показано</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Назва</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Одиниця</translation>
    </message>
    <message>
        <source>Scale, unit/V</source>
        <translation>Масштаб, од./В</translation>
    </message>
    <message>
        <source>Offset, unit</source>
        <translation>Зсув, од.</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Колір</translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation>Автодіапазон</translation>
    </message>
    <message>
        <source>Range from</source>
        <translation>Діапазон від</translation>
    </message>
    <message>
        <source>Range to</source>
        <translation>Діапазон до</translation>
    </message>
    <message>
        <source>The load resistor that makes the AT-1104&apos;s current a voltage</source>
        <translation>Навантажувальний резистор, що перетворює струм AT-1104 на напругу</translation>
    </message>
    <message>
        <source>In g (1 mA/g over R)</source>
        <translation>У g (1 мА/g на R)</translation>
    </message>
    <message>
        <source>In °C (temperature output)</source>
        <translation>У °C (температурний вихід)</translation>
    </message>
    <message>
        <source>In volts</source>
        <translation>У вольтах</translation>
    </message>
    <message>
        <source>Selected channel:</source>
        <translation>Вибраний канал:</translation>
    </message>
    <message>
        <source>R =</source>
        <translation>R =</translation>
    </message>
    <message>
        <source>value = scale × volts + offset. Codes and volts are always kept; the unit is how plots, statistics and exports show them.</source>
        <translation>значення = масштаб × вольти + зсув. Коди й вольти зберігаються завжди; одиниця — це те, як їх показують графіки, статистика й експорт.</translation>
    </message>
    <message>
        <source>Double-click to choose the colour</source>
        <translation>Двічі клацніть, щоб вибрати колір</translation>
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
        <translation>Автокореляція (завдання 9)</translation>
    </message>
    <message>
        <source>lag, s</source>
        <translation>зсув, с</translation>
    </message>
    <message>
        <source>K(τ), V²</source>
        <translation>K(τ), В²</translation>
    </message>
    <message>
        <source>Biased: sums / N</source>
        <translation>Зміщена: суми / N</translation>
    </message>
    <message>
        <source>Unbiased: sums / (N − k)</source>
        <translation>Незміщена: суми / (N − k)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>виміряна</translation>
    </message>
    <message>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <source>No autocorrelation in this result (spectra were not asked for).</source>
        <translation>У цьому результаті немає автокореляції (спектри не замовляли).</translation>
    </message>
    <message>
        <source>{0}, fitted to the ACF</source>
        <translation>{0}, апроксимована за АКФ</translation>
    </message>
    <message>
        <source>Products within each of {0} gap-free segment(s), {1} samples, about their mean {2} V; lags 0 … {3} s ({4} lags).</source>
        <translation>Добутки в межах кожного з {0} відрізків без пропусків, {1} відліків, відносно їхнього середнього {2} В; зсуви 0 … {3} с ({4} зсувів).</translation>
    </message>
</context>
<context>
    <name>CsvSource</name>
    <message>
        <source>Open a positions CSV…</source>
        <translation>Відкрити CSV положень…</translation>
    </message>
    <message>
        <source>A header with h_deg, delta_deg and U_V (other columns ignored), one row per measurement; consecutive rows at the same angles are one position.</source>
        <translation>Заголовок з h_deg, delta_deg і U_V (інші стовпці ігноруються), один рядок на вимірювання; послідовні рядки з однаковими кутами — одне положення.</translation>
    </message>
    <message>
        <source>Open a positions CSV</source>
        <translation>Відкрити CSV положень</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Файли CSV (*.csv *.txt);;Усі файли (*)</translation>
    </message>
</context>
<context>
    <name>Device</name>
    <message>
        <source>{port} is in use by another program (close the Arduino IDE, Thonny, PuTTY, a serial monitor or another Gyrosoft that has it open).</source>
        <translation>{port} зайнятий іншою програмою (закрийте Arduino IDE, Thonny, PuTTY, монітор порту або інший Gyrosoft, що його відкрив).</translation>
    </message>
    <message>
        <source>Connection to {port} lost; reconnecting</source>
        <translation>З&apos;єднання з {port} втрачено; перепідключення</translation>
    </message>
    <message>
        <source>no port given</source>
        <translation>порт не вказано</translation>
    </message>
    <message>
        <source>format must be binary or ascii (got {value!r})</source>
        <translation>format має бути binary або ascii (отримано {value!r})</translation>
    </message>
    <message>
        <source>values must be codes or volts (got {value!r})</source>
        <translation>values має бути codes або volts (отримано {value!r})</translation>
    </message>
    <message>
        <source>bits must be 1…16 (got {value})</source>
        <translation>bits має бути 1…16 (отримано {value})</translation>
    </message>
    <message>
        <source>baud must be 50…100000000 (got {value})</source>
        <translation>baud має бути 50…100000000 (отримано {value})</translation>
    </message>
    <message>
        <source>oversample must be 1…1024 (got {value})</source>
        <translation>oversample має бути 1…1024 (отримано {value})</translation>
    </message>
    <message>
        <source>silence_s must be positive (got {value})</source>
        <translation>silence_s має бути додатним (отримано {value})</translation>
    </message>
    <message>
        <source>{port}: {reason}</source>
        <translation>{port}: {reason}</translation>
    </message>
    <message>
        <source>{port}: bytes arrive but no valid frame in {s:g} s ({n:,} bytes): wrong baud rate or format? (baud {baud}, {format} format)</source>
        <translation>{port}: байти надходять, але жодного правильного кадру за {s:g} с ({n:,} байтів): хибна швидкість чи формат? (швидкість {baud} бод, формат {format})</translation>
    </message>
    <message>
        <source>No data from {port} for {s:g} s: is the device connected and sending? (baud {baud}, {format} format)</source>
        <translation>Немає даних від {port} протягом {s:g} с: чи під&apos;єднано пристрій і чи він надсилає дані? (швидкість {baud} бод, формат {format})</translation>
    </message>
    <message>
        <source>Cannot open {port}: {reason}</source>
        <translation>Не вдається відкрити {port}: {reason}</translation>
    </message>
    <message>
        <source>{port} takes the sample period in whole microseconds; Step/Points gives {us:.4f} µs. Choose Step and Points whose ratio is a whole number of µs.</source>
        <translation>{port} приймає період дискретизації в цілих мікросекундах; Крок/Точки дає {us:.4f} мкс. Виберіть Крок і Точки, відношення яких — ціле число мкс.</translation>
    </message>
    <message>
        <source>{port} kept sending ({n:,} bytes) but did not answer {command} within {s:g} s: the board is too busy streaming to read commands; choose a longer sample period or less oversampling</source>
        <translation>{port} надсилав дані ({n:,} байтів), але не відповів на {command} за {s:g} с: плата надто зайнята передаванням, щоб читати команди; виберіть довший період дискретизації або менше передискретизації</translation>
    </message>
    <message>
        <source>{port} did not answer {command} within {s:g} s and sent nothing: is the board connected, running its firmware, and is this its port?</source>
        <translation>{port} не відповів на {command} за {s:g} с і нічого не надіслав: чи під&apos;єднано плату, чи працює її прошивка і чи це її порт?</translation>
    </message>
    <message>
        <source>{port} refused {command!r}: no reason given</source>
        <translation>{port} відхилив {command!r}: причину не вказано</translation>
    </message>
    <message>
        <source>{port} refused {command!r}: {reason}</source>
        <translation>{port} відхилив {command!r}: {reason}</translation>
    </message>
    <message>
        <source>{port} answered {command} with {answer!r}, not OK or ERR</source>
        <translation>{port} відповів на {command} рядком {answer!r}, а не OK чи ERR</translation>
    </message>
    <message>
        <source>{port} sends {channels} channels of {bits}-bit codes; the settings say {set_channels} channels of {set_bits} bits</source>
        <translation>{port} надсилає {channels} каналів {bits}-бітових кодів; у налаштуваннях {set_channels} каналів по {set_bits} біт</translation>
    </message>
    <message>
        <source>Lost the connection to {port}: {reason}</source>
        <translation>Втрачено з&apos;єднання з {port}: {reason}</translation>
    </message>
    <message>
        <source>Connection to {port} lost; reconnecting…</source>
        <translation>З&apos;єднання з {port} втрачено; перепідключення…</translation>
    </message>
    <message>
        <source>the board did not answer yet</source>
        <translation>плата ще не відповіла</translation>
    </message>
    <message>
        <source>Simulator: {problems}</source>
        <translation>Симулятор: {problems}</translation>
    </message>
    <message>
        <source>Simulator: configure() must come before start()</source>
        <translation>Симулятор: configure() має передувати start()</translation>
    </message>
    <message>
        <source>Simulator: read_block() before start()</source>
        <translation>Симулятор: read_block() до start()</translation>
    </message>
    <message>
        <source>Cannot replay {file}: {reason}</source>
        <translation>Не вдається відтворити {file}: {reason}</translation>
    </message>
    <message>
        <source>{name} must be positive (got {value})</source>
        <translation>{name} має бути додатним (отримано {value})</translation>
    </message>
    <message>
        <source>pace must be &apos;realtime&apos; or &apos;fast&apos; (got {value!r})</source>
        <translation>pace має бути &apos;realtime&apos; або &apos;fast&apos; (отримано {value!r})</translation>
    </message>
    <message>
        <source>seed must be 0 or more (got {value})</source>
        <translation>seed має бути 0 або більше (отримано {value})</translation>
    </message>
    <message>
        <source>h_deg must be 0…90 (got {value:g})</source>
        <translation>h_deg має бути 0…90 (отримано {value:g})</translation>
    </message>
    <message>
        <source>delta_deg must be 0 or more and below 360 (got {value:g})</source>
        <translation>delta_deg має бути не менше 0 і менше 360 (отримано {value:g})</translation>
    </message>
    <message>
        <source>latitude_deg must be −90…90 (got {value})</source>
        <translation>latitude_deg має бути −90…90 (отримано {value})</translation>
    </message>
    <message>
        <source>{name} must be 0 or more (got {value})</source>
        <translation>{name} має бути 0 або більше (отримано {value})</translation>
    </message>
    <message>
        <source>{name} must be a finite number (got {value})</source>
        <translation>{name} має бути скінченним числом (отримано {value})</translation>
    </message>
    <message>
        <source>{name} must be from {low:g} to {high:g} (got {value:g})</source>
        <translation>{name} має бути від {low:g} до {high:g} (отримано {value:g})</translation>
    </message>
    <message>
        <source>device spec {spec!r}: {detail}</source>
        <translation>опис пристрою {spec!r}: {detail}</translation>
    </message>
    <message>
        <source>expected name=value, got {part!r}</source>
        <translation>очікувалося ім&apos;я=значення, отримано {part!r}</translation>
    </message>
    <message>
        <source>{name}={raw!r} is not a yes/no value (1/0)</source>
        <translation>{name}={raw!r} не є значенням так/ні (1/0)</translation>
    </message>
    <message>
        <source>{name}={raw!r} is not a whole number</source>
        <translation>{name}={raw!r} не є цілим числом</translation>
    </message>
    <message>
        <source>{name}={raw!r} is not a number</source>
        <translation>{name}={raw!r} не є числом</translation>
    </message>
    <message>
        <source>unknown simulator parameter {name!r} (known: {known})</source>
        <translation>невідомий параметр симулятора {name!r} (відомі: {known})</translation>
    </message>
    <message>
        <source>name the file to replay, e.g. replay:run.txt</source>
        <translation>вкажіть файл для відтворення, напр. replay:run.txt</translation>
    </message>
    <message>
        <source>unknown device kind {kind!r} (known: {known})</source>
        <translation>невідомий вид пристрою {kind!r} (відомі: {known})</translation>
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
        <translation>Послідовний порт (плата АЦП)</translation>
    </message>
    <message>
        <source>Replay a recorded file</source>
        <translation>Відтворити записаний файл</translation>
    </message>
    <message>
        <source>e.g. seed=3, white_v=0.002 (empty: defaults)</source>
        <extracomment>Each field&apos;s message line, by field: &quot;sim_options&quot;, &quot;port&quot;, &quot;baud&quot;, &quot;replay_file&quot;, and &quot;device&quot; for what belongs to no field shown (an option kept from a typed spec).</extracomment>
        <translation>напр., seed=3, white_v=0.002 (порожньо: типові)</translation>
    </message>
    <message>
        <source>Options:</source>
        <translation>Параметри:</translation>
    </message>
    <message>
        <source>A port, or any pyserial URL: socket://host:port, rfc2217://…, loop://</source>
        <translation>Порт або будь-яка URL-адреса pyserial: socket://host:port, rfc2217://…, loop://</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Оновити</translation>
    </message>
    <message>
        <source>Binary frames (every lost sample detected)</source>
        <translation>Двійкові кадри (виявляється кожен втрачений відлік)</translation>
    </message>
    <message>
        <source>ASCII lines (cannot detect a lost line)</source>
        <translation>Рядки ASCII (втрачений рядок не виявити)</translation>
    </message>
    <message>
        <source>ADC codes</source>
        <translation>Коди АЦП</translation>
    </message>
    <message>
        <source>Volts</source>
        <translation>Вольти</translation>
    </message>
    <message>
        <source>Reconnect automatically</source>
        <translation>Перепідключатися автоматично</translation>
    </message>
    <message>
        <source>When the port vanishes, wait for it and resume as a new segment</source>
        <translation>Коли порт зникає, чекати на нього й продовжити новим сегментом</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Порт:</translation>
    </message>
    <message>
        <source>Baud rate:</source>
        <translation>Швидкість, бод:</translation>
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
        <translation>Потік:</translation>
    </message>
    <message>
        <source>ASCII values are:</source>
        <translation>Значення ASCII — це:</translation>
    </message>
    <message>
        <source>ADC resolution, bits:</source>
        <translation>Розрядність АЦП, біт:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Огляд…</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Файл:</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Увімк.</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Вимк.</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>Відтворити запис</translation>
    </message>
    <message>
        <source>Recordings (*.txt *.tsv *.xlsx)</source>
        <translation>Записи (*.txt *.tsv *.xlsx)</translation>
    </message>
    <message>
        <source>Choose the file to replay.</source>
        <translation>Виберіть файл для відтворення.</translation>
    </message>
    <message>
        <source>There is no file “{0}”: choose the file to replay.</source>
        <translation>Файлу «{0}» немає: виберіть файл для відтворення.</translation>
    </message>
    <message>
        <source>Choose the port the board is connected to.</source>
        <translation>Виберіть порт, до якого підключено плату.</translation>
    </message>
    <message>
        <source>No serial port was found: connect the board and press Refresh, or type the port&apos;s name.</source>
        <translation>Послідовного порту не знайдено: підключіть плату й натисніть «Оновити» або введіть назву порту.</translation>
    </message>
    <message>
        <source>“{0}” is not a baud rate: choose one from the list, or type a whole number from {1} to {2}.</source>
        <translation>«{0}» — не швидкість передачі: виберіть зі списку або введіть ціле число від {1} до {2}.</translation>
    </message>
    <message>
        <source>These simulator options cannot be used: {0}.</source>
        <translation>Ці параметри симулятора не можна використати: {0}.</translation>
    </message>
    <message>
        <source>These port options cannot be used: {0}.</source>
        <translation>Ці параметри порту не можна використати: {0}.</translation>
    </message>
    <message>
        <source>Binary frames always carry ADC codes: this is for ASCII lines.</source>
        <translation>Двійкові кадри завжди несуть коди АЦП: це для рядків ASCII.</translation>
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
        <translation>Послідовний пристрій на {0} (лише прослуховування)</translation>
    </message>
    <message>
        <source>Replay of {0}</source>
        <translation>Відтворення {0}</translation>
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
        <translation>зупинено користувачем</translation>
    </message>
    <message>
        <source>recording length reached</source>
        <translation>досягнуто тривалості запису</translation>
    </message>
    <message>
        <source>end of the device&apos;s data</source>
        <translation>кінець даних пристрою</translation>
    </message>
    <message>
        <source>the recording filled the memory set aside for it: export it, then start again</source>
        <translation>запис заповнив виділену для нього пам&apos;ять: експортуйте його, потім почніть знову</translation>
    </message>
    <message>
        <source>write error: {reason}</source>
        <translation>помилка запису: {reason}</translation>
    </message>
    <message>
        <source>device error: {reason}</source>
        <translation>помилка пристрою: {reason}</translation>
    </message>
    <message>
        <source>internal error: {reason}</source>
        <translation>внутрішня помилка: {reason}</translation>
    </message>
    <message>
        <source>Internal error in acquisition: {reason}</source>
        <translation>Внутрішня помилка збору даних: {reason}</translation>
    </message>
    <message>
        <source>Could not finish writing the recording: {reason}</source>
        <translation>Не вдалося завершити запис: {reason}</translation>
    </message>
    <message>
        <source>device error: {note}: not back by the end of the recording length ({s:g} s)</source>
        <translation>помилка пристрою: {note}: не відновився до кінця тривалості запису ({s:g} с)</translation>
    </message>
    <message>
        <source>device error: the device sent nothing in the last {s:g} s of the recording length</source>
        <translation>помилка пристрою: пристрій нічого не надсилав в останні {s:g} с тривалості запису</translation>
    </message>
</context>
<context>
    <name>Export</name>
    <message>
        <source>{file}: a byte order mark is offered for .csv only</source>
        <translation>{file}: позначка порядку байтів (BOM) можлива лише для .csv</translation>
    </message>
    <message>
        <source>{file}: unknown export format {suffix!r}; use one of {known}</source>
        <translation>{file}: невідомий формат експорту {suffix!r}; використайте один із {known}</translation>
    </message>
    <message>
        <source>{file}: the recording holds no samples yet</source>
        <translation>{file}: запис ще не містить відліків</translation>
    </message>
    <message>
        <source>{file}: the old program&apos;s layout is offered for .xlsx only</source>
        <translation>{file}: компонування старої програми доступне лише для .xlsx</translation>
    </message>
    <message>
        <source>{file}: the span chosen holds no samples</source>
        <translation>{file}: вибраний проміжок не містить відліків</translation>
    </message>
    <message>
        <source>{file}: {n:,} samples × {channels} channels are too many for a MATLAB format 5 file (4 GiB a variable); export a time span, or use .csv</source>
        <translation>{file}: {n:,} відліків × {channels} каналів — забагато для файлу MATLAB формату 5 (4 ГіБ на змінну); експортуйте проміжок часу або використайте .csv</translation>
    </message>
    <message>
        <source>{file}: a .mat export of {n:,} samples needs about {need:.1f} GiB of memory, more than the {budget:.1f} GiB allowed (half of this machine&apos;s); export a time span, or use .csv, which streams</source>
        <translation>{file}: експорт .mat з {n:,} відліків потребує близько {need:.1f} ГіБ пам&apos;яті, більше за дозволені {budget:.1f} ГіБ (половину пам&apos;яті цього комп&apos;ютера); експортуйте проміжок часу або використайте .csv, який пишеться потоком</translation>
    </message>
    <message>
        <source>{file}: cannot be written: {reason}</source>
        <translation>{file}: не вдається записати: {reason}</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>диск заповнено</translation>
    </message>
    <message>
        <source>the disk is full (or the file grew past the largest the system allows)</source>
        <translation>диск заповнено (або файл перевищив найбільший розмір, який дозволяє система)</translation>
    </message>
    <message>
        <source>the folder is on a read-only medium</source>
        <translation>тека на носії лише для читання</translation>
    </message>
    <message>
        <source>no permission to write in that folder</source>
        <translation>немає дозволу на запис у цю теку</translation>
    </message>
    <message>
        <source>the file name is too long</source>
        <translation>ім&apos;я файлу задовге</translation>
    </message>
    <message>
        <source>that is a folder, not a file</source>
        <translation>це тека, а не файл</translation>
    </message>
    <message>
        <source>the folder does not exist</source>
        <translation>теки не існує</translation>
    </message>
    <message>
        <source>the disk quota is used up</source>
        <translation>дискову квоту вичерпано</translation>
    </message>
    <message>
        <source>{file}: the folder {folder} does not exist</source>
        <translation>{file}: теки {folder} не існує</translation>
    </message>
    <message>
        <source>{file}…: the file name is too long ({size} characters; at most {limit})</source>
        <translation>{file}…: ім&apos;я файлу задовге ({size} символів; щонайбільше {limit})</translation>
    </message>
    <message>
        <source>{file}: that is a folder, not a file</source>
        <translation>{file}: це тека, а не файл</translation>
    </message>
    <message>
        <source>{file}: the session holds no recordings</source>
        <translation>{file}: сеанс не містить записів</translation>
    </message>
    <message>
        <source>{file}: no recording of the session holds samples</source>
        <translation>{file}: жоден запис сеансу не містить відліків</translation>
    </message>
    <message>
        <source>{file}: {reason}</source>
        <translation>{file}: {reason}</translation>
    </message>
    <message>
        <source>{file}: the old program&apos;s layout holds at most {most:,} samples per channel (Excel&apos;s limit is {columns:,} columns); this recording has {n:,}. Use the standard layout, which has no such limit.</source>
        <translation>{file}: компонування старої програми вміщує щонайбільше {most:,} відліків на канал (межа Excel — {columns:,} стовпців); у цьому записі їх {n:,}. Використайте стандартне компонування, яке такої межі не має.</translation>
    </message>
</context>
<context>
    <name>ExportDialog</name>
    <message>
        <source>Text, tab-separated (*.txt)</source>
        <translation>Текст, розділений табуляцією (*.txt)</translation>
    </message>
    <message>
        <source>CSV, comma-separated (*.csv)</source>
        <translation>CSV, розділений комами (*.csv)</translation>
    </message>
    <message>
        <source>MATLAB / Octave (*.mat)</source>
        <translation>MATLAB / Octave (*.mat)</translation>
    </message>
    <message>
        <source>Export to Excel</source>
        <translation>Експорт в Excel</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Експорт</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Огляд…</translation>
    </message>
    <message>
        <source>Time and one column per channel</source>
        <translation>Час і по стовпцю на канал</translation>
    </message>
    <message>
        <source>Old Gyrosoft: channels in rows (up to 16,383 samples)</source>
        <translation>Старий Gyrosoft: канали в рядках (до 16 383 відліків)</translation>
    </message>
    <message>
        <source>Only the span shown in the plot: {0:.6g} … {1:.6g} s</source>
        <translation>Лише ділянка, показана на графіку: {0:.6g} … {1:.6g} с</translation>
    </message>
    <message>
        <source>This recording</source>
        <translation>Цей запис</translation>
    </message>
    <message>
        <source>The whole session: {0} recordings, a sheet each, and a summary</source>
        <translation>Увесь сеанс: {0} записів, по аркушу на кожен, і зведення</translation>
    </message>
    <message>
        <source>Point: 0.994 (English Excel, numpy, MATLAB)</source>
        <translation>Крапка: 0.994 (англійський Excel, numpy, MATLAB)</translation>
    </message>
    <message>
        <source>Comma: 0,994 (Ukrainian and Russian Excel)</source>
        <translation>Кома: 0,994 (український і російський Excel)</translation>
    </message>
    <message>
        <source>UTF-8 with BOM (for Excel: Cyrillic reads right)</source>
        <translation>UTF-8 з BOM (для Excel: кирилиця читається правильно)</translation>
    </message>
    <message>
        <source>UTF-8 without BOM (for pandas, numpy, MATLAB)</source>
        <translation>UTF-8 без BOM (для pandas, numpy, MATLAB)</translation>
    </message>
    <message>
        <source>Open the file when done</source>
        <translation>Відкрити файл після завершення</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Файл:</translation>
    </message>
    <message>
        <source>What:</source>
        <translation>Що:</translation>
    </message>
    <message>
        <source>Layout:</source>
        <translation>Компонування:</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Формат:</translation>
    </message>
    <message>
        <source>Decimal mark:</source>
        <translation>Десятковий знак:</translation>
    </message>
    <message>
        <source>Encoding:</source>
        <translation>Кодування:</translation>
    </message>
    <message>
        <source>Excel workbook (*.xlsx)</source>
        <translation>Книга Excel (*.xlsx)</translation>
    </message>
    <message>
        <source>Choose a file in an existing folder.</source>
        <translation>Виберіть файл в існуючій теці.</translation>
    </message>
</context>
<context>
    <name>Files</name>
    <message>
        <source>{path} is in use by another program (close it in Excel and try again)</source>
        <translation>{path} відкрито іншою програмою (закрийте його в Excel і спробуйте ще раз)</translation>
    </message>
    <message>
        <source>{name}: {base} is a device name Windows reserves, with any extension; choose another</source>
        <translation>{name}: {base} — ім’я пристрою, зарезервоване Windows з будь-яким розширенням; виберіть інше</translation>
    </message>
    <message>
        <source>{name}: Windows does not allow {chars} in a file name</source>
        <translation>{name}: Windows не дозволяє {chars} в імені файлу</translation>
    </message>
    <message>
        <source>{name}: Windows drops a trailing dot or space from a file name; remove it</source>
        <translation>{name}: Windows відкидає крапку або пробіл у кінці імені файлу; приберіть їх</translation>
    </message>
    <message>
        <source>{name}: the path is {length} characters long; on Windows it can be at most {limit} (choose a shorter folder or name)</source>
        <translation>{name}: шлях має довжину {length} символів; у Windows — не більше {limit} (виберіть коротшу теку або ім’я)</translation>
    </message>
</context>
<context>
    <name>HeadPanel</name>
    <message>
        <source>Set</source>
        <extracomment>The factory method&apos;s four positions, in order: (label, δ in degrees) with h = 0.</extracomment>
        <translation>Встановити</translation>
    </message>
    <message>
        <source>Tilt h:</source>
        <translation>Нахил h:</translation>
    </message>
    <message>
        <source>Rotation δ:</source>
        <translation>Поворот δ:</translation>
    </message>
    <message>
        <source>Position {0}</source>
        <translation>Положення {0}</translation>
    </message>
    <message>
        <source>h = 0°, δ = {0:g}°</source>
        <translation>h = 0°, δ = {0:g}°</translation>
    </message>
    <message>
        <source>Record these angles</source>
        <translation>Записати ці кути</translation>
    </message>
    <message>
        <source>Turn the dividing head by hand, then enter the angles it was set to: they are recorded with the data (nothing is moved).</source>
        <translation>Поверніть ділильну головку вручну, потім введіть кути, на які її встановлено: вони записуються разом із даними (нічого не рухається).</translation>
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
        <translation>{file}: не вдається прочитати ({reason})</translation>
    </message>
    <message>
        <source>{file}: empty file</source>
        <translation>{file}: порожній файл</translation>
    </message>
    <message>
        <source>{file}: refused: {size:,} bytes is more than the {limit:,} bytes ({mib} MiB) a file to import may have</source>
        <translation>{file}: відхилено: {size:,} байтів — більше за {limit:,} байтів ({mib} МіБ), дозволених для імпортованого файлу</translation>
    </message>
    <message>
        <source>not a zip archive, as an xlsx is</source>
        <translation>не zip-архів, яким є xlsx</translation>
    </message>
    <message>
        <source>not an Excel 97-2003 (BIFF) file</source>
        <translation>не файл Excel 97-2003 (BIFF)</translation>
    </message>
    <message>
        <source>{file}: not a readable {kind} workbook: {what}; nor a text table ({reason})</source>
        <translation>{file}: не читана книга {kind}: {what}; і не текстова таблиця ({reason})</translation>
    </message>
    <message>
        <source>{file}: refused: more than {limit:,} bytes</source>
        <translation>{file}: відхилено: понад {limit:,} байтів</translation>
    </message>
    <message>
        <source>{file}: an old Gyrosoft table holds no sample rate: it must be given (samples/s per channel, e.g. --sample-rate HZ)</source>
        <translation>{file}: таблиця старого Gyrosoft не містить частоти дискретизації: її треба вказати (відліків/с на канал, напр. --sample-rate HZ)</translation>
    </message>
    <message>
        <source>{file}: the file&apos;s own sample rate is {own:g} Hz, not the {given:g} Hz given</source>
        <translation>{file}: власна частота дискретизації файлу — {own:g} Гц, а не вказані {given:g} Гц</translation>
    </message>
    <message>
        <source>{value!r} is not a number</source>
        <translation>{value!r} не є числом</translation>
    </message>
    <message>
        <source>{file}: sheet {sheet} is empty</source>
        <translation>{file}: аркуш {sheet} порожній</translation>
    </message>
    <message>
        <source>{file}: not a readable xls workbook ({kind}: {reason})</source>
        <translation>{file}: не читана книга xls ({kind}: {reason})</translation>
    </message>
    <message>
        <source>line {line}</source>
        <translation>рядок {line}</translation>
    </message>
    <message>
        <source>sheet {sheet}, row {row}</source>
        <translation>аркуш {sheet}, рядок {row}</translation>
    </message>
    <message>
        <source>line {line}, column {column}</source>
        <translation>рядок {line}, стовпець {column}</translation>
    </message>
    <message>
        <source>sheet {sheet}, cell {cell}</source>
        <translation>аркуш {sheet}, комірка {cell}</translation>
    </message>
    <message>
        <source>{file}: {place}: {problem}</source>
        <translation>{file}: {place}: {problem}</translation>
    </message>
    <message>
        <source>{value!r} is not a finite number</source>
        <translation>{value!r} не є скінченним числом</translation>
    </message>
    <message>
        <source>an empty cell where a number belongs</source>
        <translation>порожня комірка там, де має бути число</translation>
    </message>
    <message>
        <source>{value!r} has {mark!r} as its decimal mark, {first} has {had!r}</source>
        <translation>{value!r} має десятковий знак {mark!r}, а {first} — {had!r}</translation>
    </message>
    <message>
        <source>{value!r} is too large a number</source>
        <translation>{value!r} — надто велике число</translation>
    </message>
    <message>
        <source>a new table begins before any &apos;Канал&apos; row of the one above</source>
        <translation>нова таблиця починається раніше за будь-який рядок &apos;Канал&apos; попередньої</translation>
    </message>
    <message>
        <source>expected the title {title!r} first</source>
        <translation>спочатку очікувався заголовок {title!r}</translation>
    </message>
    <message>
        <source>a second row of sample indices, with no &apos;Канал&apos; row after the first</source>
        <translation>другий рядок номерів відліків без рядка &apos;Канал&apos; після першого</translation>
    </message>
    <message>
        <source>{label!r} before any row of sample indices</source>
        <translation>{label!r} раніше за будь-який рядок номерів відліків</translation>
    </message>
    <message>
        <source>{label!r} a second time in the table of {place}</source>
        <translation>{label!r} удруге в таблиці ({place})</translation>
    </message>
    <message>
        <source>{label} has {k} values, fewer than the {n} sample indices of {place}</source>
        <translation>{label} має {k} значень, менше за {n} номерів відліків ({place})</translation>
    </message>
    <message>
        <source>{label} has {k} values, more than the {n} sample indices of {place}</source>
        <translation>{label} має {k} значень, більше за {n} номерів відліків ({place})</translation>
    </message>
    <message>
        <source>{label!r}: expected &apos;Канал N&apos;, a row of sample indices or {title!r}</source>
        <translation>{label!r}: очікувався &apos;Канал N&apos;, рядок номерів відліків або {title!r}</translation>
    </message>
    <message>
        <source>{file}: an old Gyrosoft table with no row of sample indices</source>
        <translation>{file}: таблиця старого Gyrosoft без рядка номерів відліків</translation>
    </message>
    <message>
        <source>{file}: {place}: sample indices with no &apos;Канал&apos; row after them</source>
        <translation>{file}: {place}: номери відліків без рядка &apos;Канал&apos; після них</translation>
    </message>
    <message>
        <source>{file}: {place}: this table has the channels {these}, the first one {first}</source>
        <translation>{file}: {place}: у цій таблиці канали {these}, у першій — {first}</translation>
    </message>
    <message>
        <source>sample index {index} after {before}: the indices must increase (tables in order, none repeated)</source>
        <translation>номер відліку {index} після {before}: номери мають зростати (таблиці по порядку, без повторів)</translation>
    </message>
    <message>
        <source>{value!r} is not a whole sample index</source>
        <translation>{value!r} не є цілим номером відліку</translation>
    </message>
    <message>
        <source>a row of sample indices with none in it</source>
        <translation>рядок номерів відліків без жодного номера</translation>
    </message>
    <message>
        <source>{file}: not valid UTF-16 text (byte {byte})</source>
        <translation>{file}: неправильний текст UTF-16 (байт {byte})</translation>
    </message>
    <message>
        <source>{file}: not a text table: a binary file (it holds NUL bytes)</source>
        <translation>{file}: не текстова таблиця: двійковий файл (містить байти NUL)</translation>
    </message>
    <message>
        <source>{file}: line {line}: neither UTF-8 nor cp1251 (Russian Windows) text</source>
        <translation>{file}: рядок {line}: текст ні в UTF-8, ні в cp1251 (російська Windows)</translation>
    </message>
    <message>
        <source>{file}: no table in it (only blank or comment lines)</source>
        <translation>{file}: таблиці немає (лише порожні рядки або коментарі)</translation>
    </message>
    <message>
        <source>{file}: line {line}: an old Gyrosoft table, but not tab- or ;-separated</source>
        <translation>{file}: рядок {line}: таблиця старого Gyrosoft, але не розділена табуляціями чи ;</translation>
    </message>
    <message>
        <source>{file}: no rows of data after the header (line {line})</source>
        <translation>{file}: після заголовка (рядок {line}) немає рядків даних</translation>
    </message>
    <message>
        <source>line {line}: {n} cells, the header (line {header}) has {k}</source>
        <translation>рядок {line}: комірок {n}, а в заголовку (рядок {header}) — {k}</translation>
    </message>
    <message>
        <source>{file}: {place}</source>
        <translation>{file}: {place}</translation>
    </message>
    <message>
        <source>{file}: line {line}: not a table Gyrosoft knows: expected the old Gyrosoft layout ({title!r} first), a Gyrosoft export, or a header row, then rows of a time in seconds and one value per channel, separated by commas, semicolons or tabs</source>
        <translation>{file}: рядок {line}: таблиця, невідома Gyrosoft: очікувалося компонування старого Gyrosoft ({title!r} спочатку), експорт Gyrosoft або рядок заголовка, а далі рядки з часом у секундах і значенням на кожен канал, розділені комами, крапками з комою чи табуляціями</translation>
    </message>
    <message>
        <source>the header (line {line})</source>
        <translation>заголовок (рядок {line})</translation>
    </message>
    <message>
        <source>{cell!r} is not a number</source>
        <translation>{cell!r} не є числом</translation>
    </message>
    <message>
        <source>{cell!r} has {other!r} as its decimal mark, {at} has {mark!r}</source>
        <translation>{cell!r} має десятковий знак {other!r}, а {at} — {mark!r}</translation>
    </message>
    <message>
        <source>{file}: {reason}</source>
        <translation>{file}: {reason}</translation>
    </message>
    <message>
        <source>{file}: no rows of data after {place}</source>
        <translation>{file}: немає рядків даних після: {place}</translation>
    </message>
    <message>
        <source>{file}: {n} columns, {place} has {k}</source>
        <translation>{file}: стовпців {n}, а {place} має {k}</translation>
    </message>
    <message>
        <source>{file}: a time column and at least one channel are needed</source>
        <translation>{file}: потрібні стовпець часу й принаймні один канал</translation>
    </message>
    <message>
        <source>{file}: line {line}: a number too large for a float</source>
        <translation>{file}: рядок {line}: число, надто велике для числа з рухомою комою</translation>
    </message>
    <message>
        <source>{file}: line {line}: {n} cells, {place} has {k}</source>
        <translation>{file}: рядок {line}: комірок {n}, а {place} має {k}</translation>
    </message>
    <message>
        <source>{file}: {place}: an empty cell</source>
        <translation>{file}: {place}: порожня комірка</translation>
    </message>
    <message>
        <source>{file}: line {line}: the time {t!r} s does not come after {before!r} s</source>
        <translation>{file}: рядок {line}: час {t!r} с не йде після {before!r} с</translation>
    </message>
    <message>
        <source>{file}: one row: its sample rate cannot be told from its time; give it</source>
        <translation>{file}: один рядок: частоту дискретизації не визначити за його часом; вкажіть її</translation>
    </message>
    <message>
        <source>{file}: line {line}: the time {t!r} s is not on the {rate:g} Hz sample clock of the other rows (times must be uniform to {tolerance:g} of a period; missing rows may only skip whole periods)</source>
        <translation>{file}: рядок {line}: час {t!r} с не лежить на сітці дискретизації {rate:g} Гц інших рядків (час має бути рівномірним з точністю до {tolerance:g} періоду; пропущені рядки можуть пропускати лише цілі періоди)</translation>
    </message>
    <message>
        <source>{error} (sheet {sheet}, row {row})</source>
        <translation>{error} (аркуш {sheet}, рядок {row})</translation>
    </message>
    <message>
        <source>{file}: {place}: {value!r}: neither the old Gyrosoft layout ({title!r} in the first row) nor a Gyrosoft export (sheets Data and Metadata)</source>
        <translation>{file}: {place}: {value!r}: ні компонування старого Gyrosoft ({title!r} у першому рядку), ні експорт Gyrosoft (аркуші Data і Metadata)</translation>
    </message>
    <message>
        <source>{file}: unusable rate or conversion in the metadata ({reason})</source>
        <translation>{file}: непридатна частота або перетворення в метаданих ({reason})</translation>
    </message>
    <message>
        <source>{file}: {label}, sample {index}: not a value of the ADC the metadata describes (edited by hand?)</source>
        <translation>{file}: {label}, відлік {index}: не значення АЦП, описаного в метаданих (редаговано вручну?)</translation>
    </message>
    <message>
        <source>{file}: a workbook without sheets</source>
        <translation>{file}: книга без аркушів</translation>
    </message>
    <message>
        <source>{file}: {place}: {value!r}: not the old Gyrosoft layout ({title!r} in the first row)</source>
        <translation>{file}: {place}: {value!r}: не компонування старого Gyrosoft ({title!r} у першому рядку)</translation>
    </message>
    <message>
        <source>{file}: no such file</source>
        <translation>{file}: такого файлу немає</translation>
    </message>
    <message>
        <source>{file}: {channels} channels; Gyrosoft handles at most {most}</source>
        <translation>{file}: {channels} каналів; Gyrosoft обробляє щонайбільше {most}</translation>
    </message>
    <message>
        <source>{file}: holds volts as recorded (an imported table), not ADC codes: it cannot be read back as a device&apos;s codes</source>
        <translation>{file}: містить вольти, як їх записано (імпортована таблиця), а не коди АЦП: його не можна прочитати як коди пристрою</translation>
    </message>
    <message>
        <source>{file}: not a Gyrosoft recording (.txt, .tsv, .csv or .xlsx)</source>
        <translation>{file}: не запис Gyrosoft (.txt, .tsv, .csv або .xlsx)</translation>
    </message>
    <message>
        <source>{file}: no column header after the metadata</source>
        <translation>{file}: після метаданих немає заголовка стовпців</translation>
    </message>
    <message>
        <source>{file}: not a text file in UTF-8</source>
        <translation>{file}: не текстовий файл у UTF-8</translation>
    </message>
    <message>
        <source>line {line}: {text}</source>
        <translation>рядок {line}: {text}</translation>
    </message>
    <message>
        <source>{file}: reading xlsx needs the defusedxml package (protection against XML entity attacks); install it</source>
        <translation>{file}: для читання xlsx потрібен пакет defusedxml (захист від атак через сутності XML); установіть його</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook: not a zip archive, as an xlsx is</source>
        <translation>{file}: не читана книга xlsx: не zip-архів, яким є xlsx</translation>
    </message>
    <message>
        <source>{file}: refused: the zip holds {n:,} files, more than the {most:,} an xlsx may have</source>
        <translation>{file}: відхилено: zip містить {n:,} файлів, більше за {most:,}, які може мати xlsx</translation>
    </message>
    <message>
        <source>{file}: refused: it would unpack to {total:,} bytes, more than the limit of {limit:,} bytes ({mib} MiB) for an xlsx (a zip bomb?)</source>
        <translation>{file}: відхилено: розпакувався б у {total:,} байтів, більше за межу {limit:,} байтів ({mib} МіБ) для xlsx (zip-бомба?)</translation>
    </message>
    <message>
        <source>{file}: refused: {member} would unpack {ratio:,.0f} times its packed size, more than the limit of {limit} (a zip bomb?)</source>
        <translation>{file}: відхилено: {member} розпакувався б у {ratio:,.0f} разів більше за стиснений розмір, понад межу {limit} (zip-бомба?)</translation>
    </message>
    <message>
        <source>{file}: refused: {member} declares a document type or entities, which no xlsx needs (an XML entity attack?)</source>
        <translation>{file}: відхилено: {member} оголошує тип документа або сутності, які жодному xlsx не потрібні (атака через сутності XML?)</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook: truncated or damaged ({reason})</source>
        <translation>{file}: не читана книга xlsx: обрізана або пошкоджена ({reason})</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook: refused: its XML declares entities or a document type, which no xlsx needs (an XML entity attack?) ({kind})</source>
        <translation>{file}: не читана книга xlsx: відхилено: її XML оголошує сутності або тип документа, які жодному xlsx не потрібні (атака через сутності XML?) ({kind})</translation>
    </message>
    <message>
        <source>{file}: not a readable xlsx workbook ({kind}: {reason})</source>
        <translation>{file}: не читана книга xlsx ({kind}: {reason})</translation>
    </message>
    <message>
        <source>{file}: no Data and Metadata sheets: not a Gyrosoft export</source>
        <translation>{file}: немає аркушів Data і Metadata: не експорт Gyrosoft</translation>
    </message>
    <message>
        <source>{file}: unusable sample_rate_hz in the metadata ({reason})</source>
        <translation>{file}: непридатне sample_rate_hz у метаданих ({reason})</translation>
    </message>
    <message>
        <source>{file}: row {row}: the time is not on the sample clock the metadata describes (edited by hand?)</source>
        <translation>{file}: рядок {row}: час не лежить на сітці дискретизації, описаній у метаданих (редаговано вручну?)</translation>
    </message>
    <message>
        <source>{file}: the metadata says {claim} (edited by hand?)</source>
        <translation>{file}: у метаданих зазначено {claim} (редаговано вручну?)</translation>
    </message>
    <message>
        <source>{claimed!r} channels; the table has {n}</source>
        <translation>каналів: {claimed!r}; у таблиці їх {n}</translation>
    </message>
    <message>
        <source>{claimed!r} samples per channel; the table has {n}</source>
        <translation>відліків на канал: {claimed!r}; у таблиці їх {n}</translation>
    </message>
    <message>
        <source>gaps: {text!r}, not a list of {{index, count}}</source>
        <translation>пропуски: {text!r}, а не список {{index, count}}</translation>
    </message>
    <message>
        <source>events: {text!r}, not a list of {{index, kind, …}}</source>
        <translation>події: {text!r}, а не список {{index, kind, …}}</translation>
    </message>
    <message>
        <source>no gap of {n} samples at sample {index}, where the rows have one</source>
        <translation>немає пропуску в {n} відліків на відліку {index}, де він є в рядках</translation>
    </message>
    <message>
        <source>{lost!r} samples lost; its gaps add up to {n}</source>
        <translation>втрачено відліків: {lost!r}; її пропуски в сумі дають {n}</translation>
    </message>
    <message>
        <source>{file}: the metadata lacks {key!r}: not a Gyrosoft export</source>
        <translation>{file}: у метаданих немає {key!r}: не експорт Gyrosoft</translation>
    </message>
    <message>
        <source>{file}: the old program&apos;s layout (channels in rows) holds no sample rate or ADC description: not a Gyrosoft export that can be read back</source>
        <translation>{file}: компонування старої програми (канали в рядках) не містить частоти дискретизації чи опису АЦП: це не експорт Gyrosoft, який можна прочитати назад</translation>
    </message>
    <message>
        <source>{file}: sheet {sheet}, row {row}: not a row of numbers</source>
        <translation>{file}: аркуш {sheet}, рядок {row}: не рядок чисел</translation>
    </message>
    <message>
        <source>{file}: unusable conversion in the metadata ({reason})</source>
        <translation>{file}: непридатне перетворення в метаданих ({reason})</translation>
    </message>
    <message>
        <source>{file}: row {row}: values are not those of the ADC and sample clock the metadata describes (edited by hand?)</source>
        <translation>{file}: рядок {row}: значення не відповідають АЦП і сітці дискретизації, описаним у метаданих (редаговано вручну?)</translation>
    </message>
    <message>
        <source>{file}: sample_rate_hz must be from {low:g} to {high:g} (got {rate!r})</source>
        <translation>{file}: sample_rate_hz має бути від {low:g} до {high:g} (отримано {rate!r})</translation>
    </message>
    <message>
        <source>{file}: no samples</source>
        <translation>{file}: немає відліків</translation>
    </message>
    <message>
        <source>{file}: expected a time column and one column per channel</source>
        <translation>{file}: очікувався стовпець часу й по стовпцю на канал</translation>
    </message>
    <message>
        <source>{file}: row {row}: a value that is not a number</source>
        <translation>{file}: рядок {row}: значення, яке не є числом</translation>
    </message>
</context>
<context>
    <name>Job</name>
    <message>
        <source>Cancel</source>
        <extracomment>The work ended: its result (None when cancelled or failed), the error sentence (&quot;&quot; if none) and whether it was cancelled.</extracomment>
        <translation>Скасувати</translation>
    </message>
</context>
<context>
    <name>LivePlots</name>
    <message>
        <source>Time</source>
        <extracomment>The user panned or zoomed the time axis by hand (so following the latest data stopped). A cursor moved (its times in seconds, or None when the cursors are off).</extracomment>
        <translation>Час</translation>
    </message>
</context>
<context>
    <name>LiveSpectrum</name>
    <message>
        <source>Live: waiting for a recording to start (Start, or Record and analyse).</source>
        <extracomment>A new live estimate (a Spectrum, or None to hide it) and the sentence saying what it used.</extracomment>
        <translation>Наживо: очікування початку запису (Пуск або «Записати й аналізувати»).</translation>
    </message>
    <message>
        <source>Live: {0}</source>
        <translation>Наживо: {0}</translation>
    </message>
    <message>
        <source>Live: the last {0} s up to {1} s — {2} samples, {3} frames of {4}.</source>
        <translation>Наживо: останні {0} с до {1} с — {2} відліків, {3} кадрів з {4}.</translation>
    </message>
</context>
<context>
    <name>LocalGravity</name>
    <message>
        <source>The lab&apos;s site (Kyiv, 50.45° N, 180 m)</source>
        <translation>Місце лабораторії (Київ, 50,45° пн. ш., 180 м)</translation>
    </message>
    <message>
        <source>g =</source>
        <translation>g =</translation>
    </message>
    <message>
        <source>At latitude</source>
        <translation>На широті</translation>
    </message>
    <message>
        <source>height</source>
        <translation>висота</translation>
    </message>
    <message>
        <source>Local g: {0:.5f} m/s²</source>
        <translation>Місцеве g: {0:.5f} м/с²</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Stored device unusable ({0}); using the simulator.</source>
        <translation>Збережений пристрій непридатний ({0}); використовується симулятор.</translation>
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
        <translation>Наступне положення</translation>
    </message>
    <message>
        <source>Settings…</source>
        <translation>Параметри…</translation>
    </message>
    <message>
        <source>Channels…</source>
        <translation>Канали…</translation>
    </message>
    <message>
        <source>Axes…</source>
        <translation>Осі…</translation>
    </message>
    <message>
        <source>Follow the latest data</source>
        <translation>Стежити за останніми даними</translation>
    </message>
    <message>
        <source>Cursors</source>
        <translation>Курсори</translation>
    </message>
    <message>
        <source>All channels in one plot</source>
        <translation>Усі канали на одному графіку</translation>
    </message>
    <message>
        <source>Table of values</source>
        <translation>Таблиця значень</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Статистика</translation>
    </message>
    <message>
        <source>Save picture…</source>
        <translation>Зберегти зображення…</translation>
    </message>
    <message>
        <source>Export to Excel…</source>
        <translation>Експорт в Excel…</translation>
    </message>
    <message>
        <source>Export to text…</source>
        <translation>Експорт у текст…</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Новий сеанс</translation>
    </message>
    <message>
        <source>Open session…</source>
        <translation>Відкрити сеанс…</translation>
    </message>
    <message>
        <source>Save session as…</source>
        <translation>Зберегти сеанс як…</translation>
    </message>
    <message>
        <source>Lab report…</source>
        <translation>Лабораторний звіт…</translation>
    </message>
    <message>
        <source>Import a table…</source>
        <translation>Імпортувати таблицю…</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Вийти</translation>
    </message>
    <message>
        <source>About Gyrosoft</source>
        <translation>Про Gyrosoft</translation>
    </message>
    <message>
        <source>Acquisition</source>
        <translation>Збирання даних</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Калібровка</translation>
    </message>
    <message>
        <source>Spectra &amp;&amp; noise</source>
        <translation>Спектри та шум</translation>
    </message>
    <message>
        <source>Dividing head</source>
        <translation>Ділильна головка</translation>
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
        <translation>Нещодавні</translation>
    </message>
    <message>
        <source>&amp;Acquisition</source>
        <translation>&amp;Збирання</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Вигляд</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Мова</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Довідка</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Основна</translation>
    </message>
    <message>
        <source>Cannot start</source>
        <translation>Не вдається почати</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Запуск…</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Зупинка…</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Запис</translation>
    </message>
    <message>
        <source>Stopped: {0}</source>
        <translation>Зупинено: {0}</translation>
    </message>
    <message>
        <source>Acquisition stopped</source>
        <translation>Збирання даних зупинено</translation>
    </message>
    <message>
        <source>{0}

The {1} samples recorded before this are kept.</source>
        <translation>{0}

{1} відліків, записаних до цього, збережено.</translation>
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
        <translation>Чернетковий сеанс — Gyrosoft</translation>
    </message>
    <message>
        <source>{0} — Gyrosoft</source>
        <translation>{0} — Gyrosoft</translation>
    </message>
    <message>
        <source>Dividing head: h = {0:g}°, δ = {1:g}°</source>
        <translation>Ділильна головка: h = {0:g}°, δ = {1:g}°</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Зберегти зображення</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Зображення PNG (*.png);;Рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>Saved the picture as {0}</source>
        <translation>Зображення збережено як {0}</translation>
    </message>
    <message>
        <source>Replace file?</source>
        <translation>Замінити файл?</translation>
    </message>
    <message>
        <source>{0} exists. Replace it?</source>
        <translation>{0} існує. Замінити його?</translation>
    </message>
    <message>
        <source>Writing {0}…</source>
        <translation>Запис {0}…</translation>
    </message>
    <message>
        <source>Exported {0} samples to {1}</source>
        <translation>Експортовано {0} відліків у {1}</translation>
    </message>
    <message>
        <source>Export cancelled; no file was written.</source>
        <translation>Експорт скасовано; файл не записано.</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Експорт не вдався</translation>
    </message>
    <message>
        <source>Lab report</source>
        <translation>Лабораторний звіт</translation>
    </message>
    <message>
        <source>PDF document (*.pdf);;HTML page (*.html)</source>
        <translation>Документ PDF (*.pdf);;Сторінка HTML (*.html)</translation>
    </message>
    <message>
        <source>Building the lab report…</source>
        <translation>Складання лабораторного звіту…</translation>
    </message>
    <message>
        <source>Wrote the lab report to {0}</source>
        <translation>Лабораторний звіт записано у {0}</translation>
    </message>
    <message>
        <source>Lab report cancelled; no file was written.</source>
        <translation>Лабораторний звіт скасовано; файл не записано.</translation>
    </message>
    <message>
        <source>Gyrosoft {0}

The lab program for the AT-1104 accelerometer on an optical dividing head: acquisition, statistics and export today, calibration and noise analysis next.</source>
        <translation>Gyrosoft {0}

Лабораторна програма для акселерометра AT-1104 на оптичній ділильній головці: збирання даних, статистика й експорт, калібровка й аналіз шуму.</translation>
    </message>
    <message>
        <source>Imported as a new recording of the session</source>
        <translation>Імпортовано як новий запис сеансу</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(поки немає)</translation>
    </message>
</context>
<context>
    <name>MethodBox</name>
    <message>
        <source>Factory method</source>
        <translation>Заводська методика</translation>
    </message>
    <message>
        <source>Static characteristic</source>
        <translation>Статична характеристика</translation>
    </message>
    <message>
        <source>Least squares on the manual&apos;s model</source>
        <translation>Найменші квадрати за моделлю посібника</translation>
    </message>
    <message>
        <source>Full turn by Fourier coefficients</source>
        <translation>Повний оберт за коефіцієнтами Фур&apos;є</translation>
    </message>
    <message>
        <source>Load resistor R:</source>
        <translation>Навантажувальний резистор R:</translation>
    </message>
    <message>
        <source>Gives Ki = Ku/R, judged against the datasheet&apos;s 1 mA/g ± 15 %</source>
        <translation>Дає Ki = Ku/R, порівняно з паспортними 1 мА/g ± 15 %</translation>
    </message>
    <message>
        <source>Nominal K:</source>
        <translation>Номінальний K:</translation>
    </message>
    <message>
        <source>The passport scale factor: δM = K/K_nominal − 1</source>
        <translation>Паспортний масштабний коефіцієнт: δM = K/K_nominal − 1</translation>
    </message>
    <message>
        <source>IEEE Std 1293 term: offered where the plan identifies it</source>
        <translation>Член за IEEE Std 1293: пропонується, де план його ідентифікує</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Метод:</translation>
    </message>
    <message>
        <source>Extra terms:</source>
        <translation>Додаткові члени:</translation>
    </message>
</context>
<context>
    <name>ModelsView</name>
    <message>
        <source>{0} = {1:g} (fixed)</source>
        <translation>{0} = {1:g} (фіксовано)</translation>
    </message>
    <message>
        <source>Models fitted (tasks 11–12)</source>
        <extracomment>The user chose the model to draw (its name).</extracomment>
        <translation>Апроксимовані моделі (завдання 11–12)</translation>
    </message>
    <message>
        <source>The PSD fits (Whittle likelihood on the Welch estimate, with a white floor) choose the model: the fewest parameters among those within 2 of the lowest AIC; a searched frequency counts 2·ln(bins). The ACF fits (least squares on the unbiased ACF) are the manual&apos;s task 11; their AIC compares them with one another only.</source>
        <translation>Апроксимації СГП (правдоподібність Віттла за оцінкою Велча, з білим рівнем) вибирають модель: найменше параметрів серед тих, що в межах 2 від найменшого AIC; шукана частота рахується як 2·ln(бінів). Апроксимації АКФ (найменші квадрати за незміщеною АКФ) — це завдання 11 посібника; їхній AIC порівнює їх лише між собою.</translation>
    </message>
    <message>
        <source>Model drawn:</source>
        <translation>Показана модель:</translation>
    </message>
    <message>
        <source>No models in this result (spectra were not asked for).</source>
        <translation>У цьому результаті немає моделей (спектри не замовляли).</translation>
    </message>
    <message>
        <source>chosen by AIC: {0}</source>
        <translation>вибрано за AIC: {0}</translation>
    </message>
    <message>
        <source>no model could be fitted</source>
        <translation>жодну модель не вдалося апроксимувати</translation>
    </message>
    <message>
        <source>PSD</source>
        <translation>СГП</translation>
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
        <translation>Апроксимовано за</translation>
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
        <translation>СКЗ залишків</translation>
    </message>
    <message>
        <source>unit</source>
        <translation>одиниця</translation>
    </message>
    <message>
        <source>White floor a, V²/Hz</source>
        <translation>Білий рівень a, В²/Гц</translation>
    </message>
    <message>
        <source>Parameters ± standard errors</source>
        <translation>Параметри ± стандартні похибки</translation>
    </message>
    <message>
        <source>{0}: {1};  one-sided {2}.</source>
        <translation>{0}: {1};  однобічний {2}.</translation>
    </message>
</context>
<context>
    <name>Noise</name>
    <message>
        <source>the confidence must be between 0 and 1, got {confidence}</source>
        <translation>довірча ймовірність має бути між 0 і 1, отримано {confidence}</translation>
    </message>
    <message>
        <source>too few samples for an Allan deviation: the longest gap-free run has {n}</source>
        <translation>замало відліків для девіації Аллана: найдовший відрізок без пропусків має {n}</translation>
    </message>
    <message>
        <source>too few spectral bins ({bins}) to fit {params} parameters</source>
        <translation>замало спектральних бінів ({bins}), щоб апроксимувати {params} параметрів</translation>
    </message>
    <message>
        <source>the fit did not converge</source>
        <translation>апроксимація не збіглася</translation>
    </message>
    <message>
        <source>too few lags ({lags}) to fit {params} parameters</source>
        <translation>замало зсувів ({lags}), щоб апроксимувати {params} параметрів</translation>
    </message>
    <message>
        <source>{equation};  plus white noise of intensity {a} V²/Hz (one-sided level {level})</source>
        <translation>{equation};  плюс білий шум інтенсивності {a} В²/Гц (однобічний рівень {level})</translation>
    </message>
    <message>
        <source>ε(t) = {A}·cos(2π·{f0}·t + φ), φ uniform on [0, 2π): a sine, no noise filter</source>
        <translation>ε(t) = {A}·cos(2π·{f0}·t + φ), φ рівномірна на [0, 2π): синусоїда, без фільтра шуму</translation>
    </message>
    <message>
        <source>ε(t) = {k}·w(t)</source>
        <translation>ε(t) = {k}·w(t)</translation>
    </message>
    <message>
        <source>ε = w(t) through an ideal low-pass at B = {B} Hz, level a = {a} V²/Hz: no finite-order filter</source>
        <translation>ε = w(t) через ідеальний фільтр нижніх частот із B = {B} Гц, рівень a = {a} В²/Гц: немає фільтра скінченного порядку</translation>
    </message>
    <message>
        <source>no shaping filter: σ and μ must be positive (σ = {sigma}, μ = {mu})</source>
        <translation>немає формувального фільтра: σ і μ мають бути додатними (σ = {sigma}, μ = {mu})</translation>
    </message>
    <message>
        <source>ε̇ + {mu}·ε = {gain}·w(t)   (μ = {mu} 1/s, σ√(2μ) = {gain})</source>
        <translation>ε̇ + {mu}·ε = {gain}·w(t)   (μ = {mu} 1/с, σ√(2μ) = {gain})</translation>
    </message>
    <message>
        <source>not a valid correlation function: |c|·ω0 = {cw0:.4g} exceeds b·μ = {bmu:.4g} (its spectral density would be negative), so no shaping filter exists</source>
        <translation>недопустима кореляційна функція: |c|·ω0 = {cw0:.4g} перевищує b·μ = {bmu:.4g} (її спектральна густина була б від&apos;ємною), тож формувального фільтра не існує</translation>
    </message>
    <message>
        <source>ε̈ + {two_mu}·ε̇ + {d2}·ε = {rhs}   (d² = μ² + ω0² = {d2} 1/s², β1 = σ√(2(bμ − cω0)) = {beta1}, β0 = dσ√(2(bμ + cω0)) = {beta0})</source>
        <translation>ε̈ + {two_mu}·ε̇ + {d2}·ε = {rhs}   (d² = μ² + ω0² = {d2} 1/с², β1 = σ√(2(bμ − cω0)) = {beta1}, β0 = dσ√(2(bμ + cω0)) = {beta0})</translation>
    </message>
    <message>
        <source>unknown window {window!r}</source>
        <translation>невідоме вікно {window!r}</translation>
    </message>
    <message>
        <source>the Welch segment must be at least 2 samples</source>
        <translation>сегмент Велча має містити щонайменше 2 відліки</translation>
    </message>
    <message>
        <source>the overlap must be from 0 up to (not including) 1, got {overlap}</source>
        <translation>перекриття має бути від 0 до 1 (не включно), отримано {overlap}</translation>
    </message>
    <message>
        <source>no gap-free stretch is as long as one Welch segment ({length} samples; the longest has {longest})</source>
        <translation>жоден відрізок без пропусків не довший за один сегмент Велча ({length} відліків; найдовший має {longest})</translation>
    </message>
    <message>
        <source>too few samples: {n} (at least {minimum} are needed)</source>
        <translation>замало відліків: {n} (потрібно щонайменше {minimum})</translation>
    </message>
    <message>
        <source>the signal holds values that are not finite numbers</source>
        <translation>сигнал містить значення, що не є скінченними числами</translation>
    </message>
    <message>
        <source>the signal is constant ({value} V): it has no random component</source>
        <translation>сигнал сталий ({value} В): у ньому немає випадкової складової</translation>
    </message>
    <message>
        <source>the Allan deviation used {used} of {total} samples (runs too short for 2τ0)</source>
        <translation>девіація Аллана використала {used} з {total} відліків (відрізки закороткі для 2τ0)</translation>
    </message>
    <message>
        <source>too few samples for spectra: the longest gap-free run has {n}</source>
        <translation>замало відліків для спектрів: найдовший відрізок без пропусків має {n}</translation>
    </message>
    <message>
        <source>Welch&apos;s estimate used {used} of {total} samples (stretches shorter than a frame)</source>
        <translation>оцінка Велча використала {used} з {total} відліків (відрізки, коротші за кадр)</translation>
    </message>
    <message>
        <source>the periodogram is left out: {n} samples are more than {limit} (Welch&apos;s stands)</source>
        <translation>періодограму пропущено: {n} відліків більше за {limit} (оцінка Велча лишається)</translation>
    </message>
    <message>
        <source>no valid shaping filter to simulate</source>
        <translation>немає допустимого формувального фільтра для моделювання</translation>
    </message>
</context>
<context>
    <name>NoiseForm</name>
    <message>
        <source>Only the span selected</source>
        <extracomment>The periodogram of a longer span is left out (Welch&apos;s stands): its bins, hundreds of thousands of numbers, would make the result kept in the session megabytes of JSON, which cannot be written or read without holding up the window.</extracomment>
        <translation>Лише вибрана ділянка</translation>
    </message>
    <message>
        <source>The span selected on the Acquisition tab&apos;s plot: between the cursors, or in view</source>
        <translation>Ділянка, вибрана на графіку вкладки «Збирання даних»: між курсорами або у видимій області</translation>
    </message>
    <message>
        <source>Analyse</source>
        <translation>Аналізувати</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Скасувати</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>Дані</translation>
    </message>
    <message>
        <source>Channel:</source>
        <translation>Канал:</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>автоматично</translation>
    </message>
    <message>
        <source>octave</source>
        <translation>октавні</translation>
    </message>
    <message>
        <source>dense, 10 a decade</source>
        <translation>щільні, 10 на декаду</translation>
    </message>
    <message>
        <source>Octave: τ of 1, 2, 4 … samples; dense: 10 τ per decade</source>
        <translation>Октавні: τ з 1, 2, 4 … відліків; щільні: 10 τ на декаду</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Параметри</translation>
    </message>
    <message>
        <source>Welch frame:</source>
        <translation>Кадр Велча:</translation>
    </message>
    <message>
        <source>Window:</source>
        <translation>Вікно:</translation>
    </message>
    <message>
        <source>Overlap:</source>
        <translation>Перекриття:</translation>
    </message>
    <message>
        <source>ACF lags up to:</source>
        <translation>Зсуви АКФ до:</translation>
    </message>
    <message>
        <source>Allan τ:</source>
        <translation>τ Аллана:</translation>
    </message>
    <message>
        <source>Confidence:</source>
        <translation>Довірча ймовірність:</translation>
    </message>
    <message>
        <source>Record and analyse</source>
        <translation>Записати й аналізувати</translation>
    </message>
    <message>
        <source>Record for the task</source>
        <translation>Запис для завдання</translation>
    </message>
    <message>
        <source>Length:</source>
        <translation>Тривалість:</translation>
    </message>
    <message>
        <source>Sample period:</source>
        <translation>Період дискретизації:</translation>
    </message>
    <message>
        <source>At the head&apos;s current position; your acquisition settings come back afterwards.</source>
        <translation>У поточному положенні головки; ваші параметри збирання даних повернуться після цього.</translation>
    </message>
    <message>
        <source>Follow the recording</source>
        <translation>Стежити за записом</translation>
    </message>
    <message>
        <source>Welch&apos;s estimate of the last seconds of the recording being made</source>
        <translation>Оцінка Велча за останні секунди запису, що триває</translation>
    </message>
    <message>
        <source>Live spectrum</source>
        <translation>Живий спектр</translation>
    </message>
    <message>
        <source>The last:</source>
        <translation>Останні:</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Видалити</translation>
    </message>
    <message>
        <source>Kept in the session</source>
        <translation>Збережено в сеансі</translation>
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
        <translation>Кореляція</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation>Спектр</translation>
    </message>
    <message>
        <source>Models</source>
        <translation>Моделі</translation>
    </message>
    <message>
        <source>Shaping &amp;&amp; simulation</source>
        <translation>Формування та моделювання</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Девіація Аллана</translation>
    </message>
    <message>
        <source>Channel {0}</source>
        <translation>Канал {0}</translation>
    </message>
    <message>
        <source>No recording shown: choose one in Recordings, or record.</source>
        <translation>Запис не показано: виберіть його в «Записах» або запишіть.</translation>
    </message>
    <message>
        <source>“{0}”, all of it.</source>
        <translation>«{0}», повністю.</translation>
    </message>
    <message>
        <source>“{0}”, selected: {1} s … {2} s.</source>
        <translation>«{0}», вибрано: {1} с … {2} с.</translation>
    </message>
    <message>
        <source>Nothing to analyse: choose a recording in Recordings, or record one.</source>
        <translation>Нічого аналізувати: виберіть запис у «Записах» або запишіть його.</translation>
    </message>
    <message>
        <source>Analysing the random component…</source>
        <translation>Аналіз випадкової складової…</translation>
    </message>
    <message>
        <source>Analysing “{0}”…</source>
        <translation>Аналіз «{0}»…</translation>
    </message>
    <message>
        <source>all</source>
        <translation>усі</translation>
    </message>
    <message>
        <source>Cancelled; nothing was kept.</source>
        <translation>Скасовано; нічого не збережено.</translation>
    </message>
    <message>
        <source>Could not analyse: {0}</source>
        <translation>Не вдалося проаналізувати: {0}</translation>
    </message>
    <message>
        <source>Analysed {0} samples.</source>
        <translation>Проаналізовано {0} відліків.</translation>
    </message>
    <message>
        <source>Kept in the session.</source>
        <translation>Збережено в сеансі.</translation>
    </message>
    <message>
        <source>Not kept in the session: {0}</source>
        <translation>Не збережено в сеансі: {0}</translation>
    </message>
    <message>
        <source>No result yet: choose a recording and a span, then Analyse.</source>
        <translation>Результату ще немає: виберіть запис і ділянку, потім «Аналізувати».</translation>
    </message>
    <message>
        <source>&lt;b&gt;{0}&lt;/b&gt;, channel {1} ({2}): {3} s … {4} s, {5} samples at {6} S/s.</source>
        <translation>&lt;b&gt;{0}&lt;/b&gt;, канал {1} ({2}): {3} с … {4} с, {5} відліків при {6} відл./с.</translation>
    </message>
    <message>
        <source>Simulating {0} samples…</source>
        <translation>Моделювання {0} відліків…</translation>
    </message>
    <message>
        <source>Could not simulate: {0}</source>
        <translation>Не вдалося змоделювати: {0}</translation>
    </message>
    <message>
        <source>Recording {0} s at {1} ms for the task; it is analysed when it ends.</source>
        <translation>Запис {0} с з кроком {1} мс для завдання; його буде проаналізовано після завершення.</translation>
    </message>
    <message>
        <source>The task&apos;s recording failed: {0}</source>
        <translation>Запис для завдання не вдався: {0}</translation>
    </message>
    <message>
        <source>The results kept in the session could not be read: {0}</source>
        <translation>Результати, збережені в сеансі, не вдалося прочитати: {0}</translation>
    </message>
    <message>
        <source>{0} (unreadable)</source>
        <translation>{0} (нечитабельний)</translation>
    </message>
    <message>
        <source>That result cannot be read by this version of Gyrosoft.</source>
        <translation>Цей результат не може прочитати ця версія Gyrosoft.</translation>
    </message>
    <message>
        <source>Shown as kept in the session.</source>
        <translation>Показано як збережено в сеансі.</translation>
    </message>
</context>
<context>
    <name>PlanBox</name>
    <message>
        <source>Factory: positions 1–4</source>
        <extracomment>the method each plan is made for (the operator may choose another)</extracomment>
        <translation>Заводська: положення 1–4</translation>
    </message>
    <message>
        <source>Static: δ 0° → 180° → 0°</source>
        <translation>Статична: δ 0° → 180° → 0°</translation>
    </message>
    <message>
        <source>Least squares: turns at tilts</source>
        <translation>Найменші квадрати: оберти при нахилах</translation>
    </message>
    <message>
        <source>Full turn in N steps</source>
        <translation>Повний оберт за N кроків</translation>
    </message>
    <message>
        <source>Custom plan</source>
        <translation>Власний план</translation>
    </message>
    <message>
        <source>h = 0°; δ = 0°, 180°, 90°, 270°</source>
        <translation>h = 0°; δ = 0°, 180°, 90°, 270°</translation>
    </message>
    <message>
        <source>and back (hysteresis)</source>
        <translation>і назад (гістерезис)</translation>
    </message>
    <message>
        <source>Step of δ:</source>
        <translation>Крок δ:</translation>
    </message>
    <message>
        <source>Tilt h:</source>
        <translation>Нахил h:</translation>
    </message>
    <message>
        <source>At least two tilts of different sin h separate Δa from μ34</source>
        <translation>Щонайменше два нахили з різним sin h відокремлюють Δa від μ34</translation>
    </message>
    <message>
        <source>Tilts h (°):</source>
        <translation>Нахили h (°):</translation>
    </message>
    <message>
        <source>Steps N:</source>
        <translation>Кроків N:</translation>
    </message>
    <message>
        <source>One position a line: h δ (degrees)
0 0
0 90
45 180</source>
        <translation>Одне положення на рядок: h δ (градуси)
0 0
0 90
45 180</translation>
    </message>
    <message>
        <source>Load a CSV…</source>
        <translation>Завантажити CSV…</translation>
    </message>
    <message>
        <source>A CSV with the columns h_deg and delta_deg (a positions CSV serves)</source>
        <translation>CSV зі стовпцями h_deg і delta_deg (підходить CSV положень)</translation>
    </message>
    <message>
        <source>One measurement is the mean of one Step of Points samples</source>
        <translation>Одне вимірювання — середнє одного Кроку з Точок відліків</translation>
    </message>
    <message>
        <source>How long the head is left to settle after a turn before recording</source>
        <translation>Скільки головка усталюється після повороту перед записом</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>План:</translation>
    </message>
    <message>
        <source>Measurements per position:</source>
        <translation>Вимірювань у положенні:</translation>
    </message>
    <message>
        <source>Settle after a turn:</source>
        <translation>Усталення після повороту:</translation>
    </message>
    <message>
        <source>Tilts must be numbers from 0 to 90°, separated by commas: “0, 45”.</source>
        <translation>Нахили мають бути числами від 0 до 90° через кому: «0, 45».</translation>
    </message>
    <message>
        <source>{0} positions</source>
        <translation>{0} положень</translation>
    </message>
    <message>
        <source>Load a plan</source>
        <translation>Завантажити план</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>Файли CSV (*.csv *.txt);;Усі файли (*)</translation>
    </message>
</context>
<context>
    <name>PlotPanel</name>
    <message>
        <source>Save…</source>
        <translation>Зберегти…</translation>
    </message>
    <message>
        <source>Save the picture as PNG or SVG</source>
        <translation>Зберегти зображення як PNG або SVG</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Зберегти зображення</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Зображення PNG (*.png);;Рисунок SVG (*.svg)</translation>
    </message>
    <message>
        <source>Could not save {0}: {1}</source>
        <translation>Не вдалося зберегти {0}: {1}</translation>
    </message>
</context>
<context>
    <name>PositionDialog</name>
    <message>
        <source>Next position</source>
        <translation>Наступне положення</translation>
    </message>
    <message>
        <source>Turn the dividing head to
h = {0:g}°,  δ = {1:g}°</source>
        <translation>Поверніть ділильну головку на
h = {0:g}°,  δ = {1:g}°</translation>
    </message>
    <message>
        <source>Tilt h as set:</source>
        <translation>Встановлений нахил h:</translation>
    </message>
    <message>
        <source>Rotation δ as set:</source>
        <translation>Встановлений поворот δ:</translation>
    </message>
    <message>
        <source>Record here</source>
        <translation>Записати тут</translation>
    </message>
    <message>
        <source>then press Enter. Correct the angles if the head stands elsewhere.</source>
        <translation>потім натисніть Enter. Виправте кути, якщо головка стоїть інакше.</translation>
    </message>
</context>
<context>
    <name>PositionsModel</name>
    <message>
        <source>Use</source>
        <extracomment>the operator included or left out a position (its row)</extracomment>
        <translation>Вжити</translation>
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
        <translation>Прохід</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>Вимірювання</translation>
    </message>
    <message>
        <source>Mean U, V</source>
        <translation>Середнє U, В</translation>
    </message>
    <message>
        <source>± SE, mV</source>
        <translation>± СП, мВ</translation>
    </message>
    <message>
        <source>Spread, mV</source>
        <translation>Розкид, мВ</translation>
    </message>
    <message>
        <source>Flags</source>
        <translation>Позначки</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Джерело</translation>
    </message>
    <message>
        <source>clipped ({0} codes at the range&apos;s end)</source>
        <translation>обмежено ({0} кодів на краю діапазону)</translation>
    </message>
    <message>
        <source>{0} samples lost</source>
        <translation>втрачено {0} відліків</translation>
    </message>
    <message>
        <source>spread far above the others&apos;</source>
        <translation>розкид значно більший, ніж в інших</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>так</translation>
    </message>
    <message>
        <source>no</source>
        <translation>ні</translation>
    </message>
    <message>
        <source>Flagged: {0}. Select the row and measure it again.</source>
        <translation>Позначено: {0}. Виберіть рядок і виміряйте його знову.</translation>
    </message>
</context>
<context>
    <name>PositionsPage</name>
    <message>
        <source>A guided plan on the dividing head</source>
        <translation>Керований план на ділильній головці</translation>
    </message>
    <message>
        <source>The session&apos;s recordings</source>
        <translation>Записи сеансу</translation>
    </message>
    <message>
        <source>Still segments of a recording</source>
        <translation>Нерухомі ділянки запису</translation>
    </message>
    <message>
        <source>A positions CSV</source>
        <translation>CSV положень</translation>
    </message>
    <message>
        <source>Start the plan</source>
        <translation>Почати план</translation>
    </message>
    <message>
        <source>Continue the plan</source>
        <translation>Продовжити план</translation>
    </message>
    <message>
        <source>The channel the accelerometer&apos;s output is on</source>
        <translation>Канал, на якому вихід акселерометра</translation>
    </message>
    <message>
        <source>Positions</source>
        <translation>Положення</translation>
    </message>
    <message>
        <source>From:</source>
        <translation>Джерело:</translation>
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
        <translation>Що визначають ці положення (найменші квадрати)</translation>
    </message>
    <message>
        <source>Measure again</source>
        <translation>Виміряти знову</translation>
    </message>
    <message>
        <source>Record the selected positions again, replacing them</source>
        <translation>Записати вибрані положення знову, замінивши їх</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Вилучити</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Експорт…</translation>
    </message>
    <message>
        <source>Positions measured</source>
        <translation>Виміряні положення</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Назва</translation>
    </message>
    <message>
        <source>Keep in the session</source>
        <translation>Зберегти в сеансі</translation>
    </message>
    <message>
        <source>Apply to channel</source>
        <translation>Застосувати до каналу</translation>
    </message>
    <message>
        <source>The channel table shows this channel in g or m/s² from now on</source>
        <translation>Відтепер таблиця каналів показує цей канал у g або м/с²</translation>
    </message>
    <message>
        <source>Kept:</source>
        <translation>Збережено:</translation>
    </message>
    <message>
        <source>in</source>
        <translation>в</translation>
    </message>
    <message>
        <source>{0}, {1} positions</source>
        <translation>{0}, {1} положень</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Калібровка</translation>
    </message>
    <message>
        <source>A recording is going on: stop it before starting a plan.</source>
        <translation>Іде запис: зупиніть його, перш ніж почати план.</translation>
    </message>
    <message>
        <source>Measuring position {0} again</source>
        <translation>Повторне вимірювання положення {0}</translation>
    </message>
    <message>
        <source>Position {0} of {1}</source>
        <translation>Положення {0} з {1}</translation>
    </message>
    <message>
        <source>Turn the dividing head to these angles, correct them below if it stands elsewhere, then press Enter.</source>
        <translation>Поверніть ділильну головку на ці кути, виправте їх нижче, якщо вона стоїть інакше, потім натисніть Enter.</translation>
    </message>
    <message>
        <source>The simulated head turns by itself.</source>
        <translation>Змодельована головка повертається сама.</translation>
    </message>
    <message>
        <source>Settling for {0:g} s…</source>
        <translation>Усталення {0:g} с…</translation>
    </message>
    <message>
        <source>Recording {0} measurements ({1:g} s)…</source>
        <translation>Запис {0} вимірювань ({1:g} с)…</translation>
    </message>
    <message>
        <source>The recording at {0} is shorter than one measurement.</source>
        <translation>Запис у {0} коротший за одне вимірювання.</translation>
    </message>
    <message>
        <source>Plan done: every position is measured.</source>
        <translation>План виконано: кожне положення виміряно.</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Готово</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>зупинено</translation>
    </message>
    <message>
        <source>Plan paused ({0}); {1} positions to go. Continue when ready.</source>
        <translation>План призупинено ({0}); лишилося {1} положень. Продовжте, коли будете готові.</translation>
    </message>
    <message>
        <source>{0}: {1}</source>
        <translation>{0}: {1}</translation>
    </message>
    <message>
        <source>{0} positions from {1}.</source>
        <translation>{0} положень з {1}.</translation>
    </message>
    <message>
        <source>Reading positions…</source>
        <translation>Читання положень…</translation>
    </message>
    <message>
        <source>the session&apos;s recordings</source>
        <translation>записи сеансу</translation>
    </message>
    <message>
        <source>still segments</source>
        <translation>нерухомі ділянки</translation>
    </message>
    <message>
        <source>No positions yet.</source>
        <translation>Положень ще немає.</translation>
    </message>
    <message>
        <source>Could not keep it: {0}</source>
        <translation>Не вдалося зберегти: {0}</translation>
    </message>
    <message>
        <source>Kept in the session as “{0}”.</source>
        <translation>Збережено в сеансі як «{0}».</translation>
    </message>
    <message>
        <source>Its positions no longer give a result.</source>
        <translation>Його положення більше не дають результату.</translation>
    </message>
    <message>
        <source>Nothing to set: start a plan.</source>
        <translation>Нічого встановлювати: почніть план.</translation>
    </message>
    <message>
        <source>There is no channel {0} in the channel table.</source>
        <translation>У таблиці каналів немає каналу {0}.</translation>
    </message>
    <message>
        <source>Channel {0} now shows {1}: (U − {2:.6g} V) / {3:.6g} V/g.</source>
        <translation>Канал {0} тепер показує {1}: (U − {2:.6g} В) / {3:.6g} В/g.</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Експортувати таблицю</translation>
    </message>
</context>
<context>
    <name>PromptPanel</name>
    <message>
        <source>Record here (Enter)</source>
        <translation>Записати тут (Enter)</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>Пропустити</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Стоп</translation>
    </message>
    <message>
        <source>As set: h</source>
        <translation>Встановлено: h</translation>
    </message>
    <message>
        <source>δ</source>
        <translation>δ</translation>
    </message>
    <message>
        <source>Nothing to set: start a plan.</source>
        <translation>Нічого встановлювати: почніть план.</translation>
    </message>
</context>
<context>
    <name>QFileDialog</name>
    <message>
        <source>&amp;Look in:</source>
        <translation>&amp;Шукати в:</translation>
    </message>
    <message>
        <source>Files of &amp;type:</source>
        <translation>&amp;Тип файлів:</translation>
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
        <translation>Середнє</translation>
    </message>
    <message>
        <source>Std dev</source>
        <translation>СКВ</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>Мін.</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Макс.</translation>
    </message>
    <message>
        <source>Peak-to-peak</source>
        <translation>Розмах</translation>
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
        <translation>Середнє, коди</translation>
    </message>
    <message>
        <source>Std dev, codes</source>
        <translation>СКВ, коди</translation>
    </message>
    <message>
        <source>P-p, codes</source>
        <translation>Розмах, коди</translation>
    </message>
    <message>
        <source>No data yet.</source>
        <translation>Даних ще немає.</translation>
    </message>
    <message>
        <source>Between the cursors</source>
        <translation>Між курсорами</translation>
    </message>
    <message>
        <source>In view</source>
        <translation>У видимій області</translation>
    </message>
    <message>
        <source>{0}: T1 = {1:.4f} s, T2 = {2:.4f} s, ΔT = {3:.4f} s, {4} samples</source>
        <translation>{0}: T1 = {1:.4f} с, T2 = {2:.4f} с, ΔT = {3:.4f} с, {4} відліків</translation>
    </message>
    <message>
        <source>volts as recorded</source>
        <translation>вольти, як записано</translation>
    </message>
</context>
<context>
    <name>Recording</name>
    <message>
        <source>{file}: cannot start a recording: {reason}</source>
        <translation>{file}: не вдається почати запис: {reason}</translation>
    </message>
    <message>
        <source>{file}: recording {id} is locked by another program</source>
        <translation>{file}: запис {id} заблоковано іншою програмою</translation>
    </message>
    <message>
        <source>{file}: up to {n:,} samples could not be written ({reason}); the rest is in the file</source>
        <translation>{file}: до {n:,} відліків не вдалося записати ({reason}); решта є у файлі</translation>
    </message>
    <message>
        <source>{file}: {reason}; the recording stopped: the {n:,} samples per channel ({s:.1f} s) committed before are kept in the file</source>
        <translation>{file}: {reason}; запис зупинено: {n:,} відліків на канал ({s:.1f} с), збережених раніше, залишаються у файлі</translation>
    </message>
</context>
<context>
    <name>RecordingBrowser</name>
    <message>
        <source>Name</source>
        <translation>Назва</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Тривалість</translation>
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
        <translation>Середнє</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Стан</translation>
    </message>
    <message>
        <source>Delete…</source>
        <translation>Видалити…</translation>
    </message>
    <message>
        <source>Notes: position, conditions, anything worth keeping</source>
        <translation>Примітки: положення, умови, усе, що варто зберегти</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>Оператор:</translation>
    </message>
    <message>
        <source>Sensor serial:</source>
        <translation>Серійний номер датчика:</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>записується</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>завершено</translation>
    </message>
    <message>
        <source>recovered after a crash</source>
        <translation>відновлено після збою</translation>
    </message>
    <message>
        <source>, {0} lost</source>
        <translation>, втрачено {0}</translation>
    </message>
    <message>
        <source>Started {0} · {1} channels at {2:g} S/s · {3} samples
{4}</source>
        <translation>Почато {0} · {1} каналів при {2:g} відл./с · {3} відліків
{4}</translation>
    </message>
    <message>
        <source>Imported from {0}</source>
        <translation>Імпортовано з {0}</translation>
    </message>
    <message>
        <source>Delete recording?</source>
        <translation>Видалити запис?</translation>
    </message>
    <message>
        <source>Delete “{0}” and all its samples from the session? This cannot be undone.</source>
        <translation>Видалити «{0}» і всі його відліки із сеансу? Це не можна скасувати.</translation>
    </message>
    <message>
        <source>Cannot delete</source>
        <translation>Не вдається видалити</translation>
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
        <translation>Відкидається після кожного повороту головки всередині запису</translation>
    </message>
    <message>
        <source>Take positions from these recordings</source>
        <translation>Взяти положення з цих записів</translation>
    </message>
    <message>
        <source>One position per recording (its head event, or h=…, δ=… in its name or notes), or one per turn of the head inside a recording:</source>
        <translation>Одне положення на запис (його подія головки або h=…, δ=… у назві чи примітках) або по одному на кожен поворот головки всередині запису:</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Усі</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Жодного</translation>
    </message>
    <message>
        <source>Settle after a turn:</source>
        <translation>Усталення після повороту:</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Factory method</source>
        <translation>Заводська методика</translation>
    </message>
    <message>
        <source>Static characteristic</source>
        <translation>Статична характеристика</translation>
    </message>
    <message>
        <source>Noise analysis (statistics, histogram, ACF, PSD, models, shaping filter)</source>
        <translation>Аналіз шуму (статистика, гістограма, АКФ, СГП, моделі, формувальний фільтр)</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Девіація Аллана</translation>
    </message>
    <message>
        <source>Least squares</source>
        <translation>Метод найменших квадратів</translation>
    </message>
    <message>
        <source>Bandwidth</source>
        <translation>Смуга пропускання</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Сеанс</translation>
    </message>
    <message>
        <source>Sensor serial number</source>
        <translation>Серійний номер датчика</translation>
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
        <translation>Місцеве g</translation>
    </message>
    <message>
        <source>Amplifier gain</source>
        <translation>Коефіцієнт підсилення</translation>
    </message>
    <message>
        <source>ADC input range</source>
        <translation>Вхідний діапазон АЦП</translation>
    </message>
    <message>
        <source>Step, points</source>
        <translation>Крок, точки</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Пристрій</translation>
    </message>
    <message>
        <source>Device identification</source>
        <translation>Ідентифікація пристрою</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Записи</translation>
    </message>
    <message>
        <source>Program</source>
        <translation>Програма</translation>
    </message>
    <message>
        <source>Lab report</source>
        <translation>Лабораторний звіт</translation>
    </message>
    <message>
        <source>AT-1104 accelerometer on an optical dividing head</source>
        <translation>Акселерометр AT-1104 на оптичній ділильній головці</translation>
    </message>
    <message>
        <source>Procedures without data in this session</source>
        <translation>Методики без даних у цьому сеансі</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>відповідає</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>не відповідає</translation>
    </message>
    <message>
        <source>inconclusive</source>
        <translation>невизначено</translation>
    </message>
    <message>
        <source>quantisation noise</source>
        <translation>шум квантування</translation>
    </message>
    <message>
        <source>velocity random walk</source>
        <translation>випадкове блукання швидкості</translation>
    </message>
    <message>
        <source>bias instability</source>
        <translation>нестабільність зміщення</translation>
    </message>
    <message>
        <source>acceleration random walk</source>
        <translation>випадкове блукання прискорення</translation>
    </message>
    <message>
        <source>As stored in the session: “{0}”.</source>
        <translation>Як збережено в сеансі: «{0}».</translation>
    </message>
    <message>
        <source>Computed from the session&apos;s recordings for this report.</source>
        <translation>Обчислено із записів сеансу для цього звіту.</translation>
    </message>
    <message>
        <source>Note: {0}</source>
        <translation>Примітка: {0}</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Величина</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значення</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Одиниця</translation>
    </message>
    <message>
        <source>Scale factor Ki, 1 mA/g ± 15 %</source>
        <translation>Масштабний коефіцієнт Ki, 1 мА/g ± 15 %</translation>
    </message>
    <message>
        <source>Null signal |A0| ≤ 20·10⁻³ g</source>
        <translation>Нульовий сигнал |A0| ≤ 20·10⁻³ g</translation>
    </message>
    <message>
        <source>Nonlinearity |H| ≤ 0.1 %</source>
        <translation>Нелінійність |H| ≤ 0,1 %</translation>
    </message>
    <message>
        <source>Datasheet limit</source>
        <translation>Межа за паспортом</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Висновок</translation>
    </message>
    <message>
        <source>Positions 1–4: h = 0°; δ = 0°, 180°, 90°, 270°; readings per position: {0}.</source>
        <translation>Положення 1–4: h = 0°; δ = 0°, 180°, 90°, 270°; відліків на положення: {0}.</translation>
    </message>
    <message>
        <source>Factory method: results</source>
        <translation>Заводська методика: результати</translation>
    </message>
    <message>
        <source>Factory method: against the datasheet</source>
        <translation>Заводська методика: порівняння з паспортом</translation>
    </message>
    <message>
        <source>bias</source>
        <translation>зміщення</translation>
    </message>
    <message>
        <source>nonlinearity</source>
        <translation>нелінійність</translation>
    </message>
    <message>
        <source>residual std</source>
        <translation>СКВ залишків</translation>
    </message>
    <message>
        <source>hysteresis</source>
        <translation>гістерезис</translation>
    </message>
    <message>
        <source>Static characteristic: the line U = K0 + K1·a</source>
        <translation>Статична характеристика: пряма U = K0 + K1·a</translation>
    </message>
    <message>
        <source>Static characteristic U(a)</source>
        <translation>Статична характеристика U(a)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>виміряна</translation>
    </message>
    <message>
        <source>fitted line</source>
        <translation>апроксимувальна пряма</translation>
    </message>
    <message>
        <source>input a, g</source>
        <translation>вхід a, g</translation>
    </message>
    <message>
        <source>output U, V</source>
        <translation>вихід U, В</translation>
    </message>
    <message>
        <source>Static characteristic: residuals from the line</source>
        <translation>Статична характеристика: залишки відносно прямої</translation>
    </message>
    <message>
        <source>residual, mV</source>
        <translation>залишок, мВ</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>кількість відліків</translation>
    </message>
    <message>
        <source>sample rate</source>
        <translation>частота дискретизації</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>середнє</translation>
    </message>
    <message>
        <source>standard deviation</source>
        <translation>середньоквадратичне відхилення</translation>
    </message>
    <message>
        <source>RMS instability</source>
        <translation>середньоквадратична нестабільність</translation>
    </message>
    <message>
        <source>minimum</source>
        <translation>мінімум</translation>
    </message>
    <message>
        <source>maximum</source>
        <translation>максимум</translation>
    </message>
    <message>
        <source>normality test p-value</source>
        <translation>p-значення тесту нормальності</translation>
    </message>
    <message>
        <source>Recording “{0}”, channel {1}: {2} samples at {3} Hz, {4} lost, {5} segment(s).</source>
        <translation>Запис «{0}», канал {1}: {2} відліків при {3} Гц, втрачено {4}, сегментів: {5}.</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Статистика</translation>
    </message>
    <message>
        <source>Statistics of the signal</source>
        <translation>Статистика сигналу</translation>
    </message>
    <message>
        <source>Histogram</source>
        <translation>Гістограма</translation>
    </message>
    <message>
        <source>Histogram of the error and the normal density</source>
        <translation>Гістограма похибки та нормальна густина</translation>
    </message>
    <message>
        <source>normal</source>
        <translation>нормальна</translation>
    </message>
    <message>
        <source>signal − mean, mV</source>
        <translation>сигнал − середнє, мВ</translation>
    </message>
    <message>
        <source>density, 1/V</source>
        <translation>густина, 1/В</translation>
    </message>
    <message>
        <source>Autocorrelation function</source>
        <translation>Автокореляційна функція</translation>
    </message>
    <message>
        <source>Autocorrelation function (biased estimate)</source>
        <translation>Автокореляційна функція (зміщена оцінка)</translation>
    </message>
    <message>
        <source>lag, s</source>
        <translation>зсув, с</translation>
    </message>
    <message>
        <source>R(τ), mV²</source>
        <translation>R(τ), мВ²</translation>
    </message>
    <message>
        <source>Welch&apos;s estimate: {0}-sample {1} frames, {2} % overlap, {3} frames; area / variance = {4}.</source>
        <translation>Оцінка Велча: кадри по {0} відліків, вікно {1}, перекриття {2} %, кадрів: {3}; площа / дисперсія = {4}.</translation>
    </message>
    <message>
        <source>Power spectral density</source>
        <translation>Спектральна густина потужності</translation>
    </message>
    <message>
        <source>Power spectral density (Welch)</source>
        <translation>Спектральна густина потужності (за Велчем)</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>PSD, V²/Hz</source>
        <translation>СГП, В²/Гц</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Параметри</translation>
    </message>
    <message>
        <source>Best</source>
        <translation>Найкраща</translation>
    </message>
    <message>
        <source>Fitted correlation models</source>
        <translation>Апроксимовані кореляційні моделі</translation>
    </message>
    <message>
        <source>The manual&apos;s models fitted to the PSD</source>
        <translation>Моделі посібника, апроксимовані за СГП</translation>
    </message>
    <message>
        <source>Chosen model: {0}.</source>
        <translation>Вибрана модель: {0}.</translation>
    </message>
    <message>
        <source>Shaping filter of the model {0}: {1}</source>
        <translation>Формувальний фільтр моделі {0}: {1}</translation>
    </message>
    <message>
        <source>Autocorrelation: measured and simulated by the shaping filter</source>
        <translation>Автокореляція: виміряна та змодельована формувальним фільтром</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>змодельована</translation>
    </message>
    <message>
        <source>PSD: measured and simulated by the shaping filter</source>
        <translation>СГП: виміряна та змодельована формувальним фільтром</translation>
    </message>
    <message>
        <source>Shaping filter and simulated noise</source>
        <translation>Формувальний фільтр і змодельований шум</translation>
    </message>
    <message>
        <source>Overlapping Allan deviation with its confidence interval</source>
        <translation>Девіація Аллана з перекриттям і її довірчий інтервал</translation>
    </message>
    <message>
        <source>interval, low</source>
        <translation>інтервал, нижня межа</translation>
    </message>
    <message>
        <source>interval, high</source>
        <translation>інтервал, верхня межа</translation>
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
        <translation>Складова шуму</translation>
    </message>
    <message>
        <source>read at τ, s</source>
        <translation>зчитано при τ, с</translation>
    </message>
    <message>
        <source>In g</source>
        <translation>У g</translation>
    </message>
    <message>
        <source>The figures are also given in g: the volts divided by K = {0} V/g (local g = {1} m/s², no bias removed); the plots are in volts.</source>
        <translation>Величини подано також у g: вольти поділено на K = {0} В/g (місцеве g = {1} м/с², зміщення не віднято); графіки — у вольтах.</translation>
    </message>
    <message>
        <source>upper bound</source>
        <translation>верхня оцінка</translation>
    </message>
    <message>
        <source>Noise terms read from the Allan deviation</source>
        <translation>Складові шуму за девіацією Аллана</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Параметр</translation>
    </message>
    <message>
        <source>Estimable</source>
        <translation>Оцінюваний</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>так</translation>
    </message>
    <message>
        <source>no</source>
        <translation>ні</translation>
    </message>
    <message>
        <source>{0} positions; rank {1} of {2} columns; condition number {3}; residual RMS {4} V.</source>
        <translation>Положень: {0}; ранг {1} з {2} стовпців; число обумовленості {3}; СКЗ залишків {4} В.</translation>
    </message>
    <message>
        <source>Least squares: estimates</source>
        <translation>Метод найменших квадратів: оцінки</translation>
    </message>
    <message>
        <source>Not identifiable apart (they enter only together): {0}.</source>
        <translation>Не ідентифікуються окремо (входять лише разом): {0}.</translation>
    </message>
    <message>
        <source>Estimable combination {0} = {1} {2}.</source>
        <translation>Оцінювана комбінація {0} = {1} {2}.</translation>
    </message>
    <message>
        <source>Terms this plan would also identify: {0}.</source>
        <translation>Члени, які цей план також ідентифікував би: {0}.</translation>
    </message>
    <message>
        <source>Least squares: residuals by position</source>
        <translation>Метод найменших квадратів: залишки за положеннями</translation>
    </message>
    <message>
        <source>position</source>
        <translation>положення</translation>
    </message>
    <message>
        <source>Least squares and identifiability</source>
        <translation>Метод найменших квадратів та ідентифіковність</translation>
    </message>
    <message>
        <source>Frequency, Hz</source>
        <translation>Частота, Гц</translation>
    </message>
    <message>
        <source>Amplitude, V</source>
        <translation>Амплітуда, В</translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation>Відношення</translation>
    </message>
    <message>
        <source>−3 dB frequency: {0} Hz (reference {1} Hz); the datasheet asks for at least {2} Hz: {3}.</source>
        <translation>Частота −3 дБ: {0} Гц (опорна {1} Гц); паспорт вимагає щонайменше {2} Гц: {3}.</translation>
    </message>
    <message>
        <source>Amplitude at each generator frequency</source>
        <translation>Амплітуда на кожній частоті генератора</translation>
    </message>
    <message>
        <source>Amplitude-frequency response</source>
        <translation>Амплітудно-частотна характеристика</translation>
    </message>
    <message>
        <source>ratio, dB</source>
        <translation>відношення, дБ</translation>
    </message>
    <message>
        <source>null signal {0}</source>
        <translation>нульовий сигнал {0}</translation>
    </message>
    <message>
        <source>noise standard deviation</source>
        <translation>СКВ шуму</translation>
    </message>
    <message>
        <source>at the output</source>
        <translation>на виході</translation>
    </message>
    <message>
        <source>Scale factor {0} V/g, local g = {1} m/s².</source>
        <translation>Масштабний коефіцієнт {0} В/g, місцеве g = {1} м/с².</translation>
    </message>
    <message>
        <source>Conversion to m/s²</source>
        <translation>Перерахунок у м/с²</translation>
    </message>
    <message>
        <source>The results in units of acceleration</source>
        <translation>Результати в одиницях прискорення</translation>
    </message>
    <message>
        <source>Bandwidth f(−3 dB) ≥ 100 Hz</source>
        <translation>Смуга пропускання f(−3 дБ) ≥ 100 Гц</translation>
    </message>
    <message>
        <source>Against the datasheet</source>
        <translation>Порівняння з паспортом</translation>
    </message>
    <message>
        <source>Pass/fail against the datasheet</source>
        <translation>Відповідність паспорту</translation>
    </message>
    <message>
        <source>A verdict is “pass” only when the value is inside the limit by more than two standard uncertainties, “fail” when outside by as much.</source>
        <translation>Висновок «відповідає» дається лише тоді, коли значення лежить усередині межі із запасом понад дві стандартні невизначеності, «не відповідає» — коли воно настільки ж поза межею.</translation>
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
        <translation>Значення</translation>
    </message>
    <message>
        <source>± 1σ</source>
        <translation>± 1σ</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Одиниця</translation>
    </message>
    <message>
        <source>Verdict / 95 % interval</source>
        <translation>Висновок / інтервал 95 %</translation>
    </message>
    <message>
        <source>not determined</source>
        <translation>не визначено</translation>
    </message>
    <message>
        <source>U{0} (δ = {1:g}°)</source>
        <translation>U{0} (δ = {1:g}°)</translation>
    </message>
    <message>
        <source>bias K0/K1</source>
        <translation>зміщення K0/K1</translation>
    </message>
    <message>
        <source>nonlinearity</source>
        <translation>нелінійність</translation>
    </message>
    <message>
        <source>% of full scale</source>
        <translation>% від повної шкали</translation>
    </message>
    <message>
        <source>residual std</source>
        <translation>СКВ залишків</translation>
    </message>
    <message>
        <source>hysteresis</source>
        <translation>гістерезис</translation>
    </message>
    <message>
        <source>not estimable</source>
        <translation>не оцінюється</translation>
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
        <translation>Заводська методика за положеннями 1–4: Ku = {0}; A0 = {1} ({2}); H = {3} ({4}).</translation>
    </message>
    <message>
        <source>Static characteristic, {0} positions: K1 = {1}; bias = {2}; nonlinearity {3} % of full scale.</source>
        <translation>Статична характеристика, {0} положень: K1 = {1}; зміщення = {2}; нелінійність {3} % від повної шкали.</translation>
    </message>
    <message>
        <source>Full turn, {0} positions at h = {1:g}°: K1 = {2}; μ33 = {3}.</source>
        <translation>Повний оберт, {0} положень при h = {1:g}°: K1 = {2}; μ33 = {3}.</translation>
    </message>
    <message>
        <source>from the residuals</source>
        <translation>із залишків</translation>
    </message>
    <message>
        <source>from the readings&apos; spread</source>
        <translation>з розкиду відліків</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>невідомо</translation>
    </message>
    <message>
        <source>Least squares, {0} positions: rank {1} of {2} columns, condition number {3}; residual rms {4} mV; σ {5}.</source>
        <translation>Найменші квадрати, {0} положень: ранг {1} з {2} стовпців, число обумовленості {3}; СКЗ залишків {4} мВ; σ {5}.</translation>
    </message>
    <message>
        <source>{0} positions: rank {1} of {2} columns, condition number {3}, {4} to spare.</source>
        <translation>{0} положень: ранг {1} з {2} стовпців, число обумовленості {3}, зайвих {4}.</translation>
    </message>
    <message>
        <source>Determined: {0}.</source>
        <translation>Визначено: {0}.</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>нічого</translation>
    </message>
    <message>
        <source>Not determined: {0}.</source>
        <translation>Не визначено: {0}.</translation>
    </message>
    <message>
        <source>The plan also identifies: {0}.</source>
        <translation>План також ідентифікує: {0}.</translation>
    </message>
    <message>
        <source>fitted, V</source>
        <translation>апроксимоване, В</translation>
    </message>
    <message>
        <source>residual, mV</source>
        <translation>залишок, мВ</translation>
    </message>
    <message>
        <source>studentized</source>
        <translation>стьюдентизований</translation>
    </message>
    <message>
        <source>outlier</source>
        <translation>викид</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>так</translation>
    </message>
    <message>
        <source>a, g</source>
        <translation>a, g</translation>
    </message>
    <message>
        <source>visit</source>
        <translation>прохід</translation>
    </message>
    <message>
        <source>position</source>
        <translation>положення</translation>
    </message>
    <message>
        <source>from U0 + Ku·a, mV</source>
        <translation>від U0 + Ku·a, мВ</translation>
    </message>
</context>
<context>
    <name>ResultView</name>
    <message>
        <source>Plots</source>
        <translation>Графіки</translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation>Залишки</translation>
    </message>
    <message>
        <source>Correlations</source>
        <translation>Кореляції</translation>
    </message>
    <message>
        <source>Save picture…</source>
        <translation>Зберегти зображення…</translation>
    </message>
    <message>
        <source>Export parameters…</source>
        <translation>Експортувати параметри…</translation>
    </message>
    <message>
        <source>Export residuals…</source>
        <translation>Експортувати залишки…</translation>
    </message>
    <message>
        <source>No result yet: measure or load positions.</source>
        <translation>Результату ще немає: виміряйте або завантажте положення.</translation>
    </message>
    <message>
        <source>Save picture</source>
        <translation>Зберегти зображення</translation>
    </message>
    <message>
        <source>Export the table</source>
        <translation>Експортувати таблицю</translation>
    </message>
</context>
<context>
    <name>SamplesTableModel</name>
    <message>
        <source>Time, s (first {0} samples)</source>
        <translation>Час, с (перші {0} відліків)</translation>
    </message>
    <message>
        <source>Time, s</source>
        <translation>Час, с</translation>
    </message>
</context>
<context>
    <name>Sequencer</name>
    <message>
        <source>A recording is going on already; stop it first.</source>
        <translation>Запис уже йде; спочатку зупиніть його.</translation>
    </message>
    <message>
        <source>The recording could not start.</source>
        <translation>Запис не вдалося почати.</translation>
    </message>
</context>
<context>
    <name>Session</name>
    <message>
        <source>{file}: no analysis {id}</source>
        <translation>{file}: немає аналізу {id}</translation>
    </message>
    <message>
        <source>{path}: that is a folder, not a session file</source>
        <translation>{path}: це тека, а не файл сеансу</translation>
    </message>
    <message>
        <source>{path}: no such session file</source>
        <translation>{path}: такого файлу сеансу немає</translation>
    </message>
    <message>
        <source>{path}: not a readable Gyrosoft session file ({reason})</source>
        <translation>{path}: це не придатний для читання файл сеансу Gyrosoft ({reason})</translation>
    </message>
    <message>
        <source>{path}: cannot be opened: {reason}</source>
        <translation>{path}: не вдається відкрити: {reason}</translation>
    </message>
    <message>
        <source>{file} is on a network drive: it is written with a rollback journal instead of a write-ahead log, so only one program at a time should record into it</source>
        <translation>{file} лежить на мережевому диску: він записується з журналом відкату замість журналу попереднього запису, тож записувати в нього має лише одна програма водночас</translation>
    </message>
    <message>
        <source>{path}: its schema version {version!r} is not a number</source>
        <translation>{path}: його версія схеми {version!r} не є числом</translation>
    </message>
    <message>
        <source>{path}: written by a newer Gyrosoft (schema {version}); this one reads up to {known}</source>
        <translation>{path}: записано новішим Gyrosoft (схема {version}); ця версія читає до {known}</translation>
    </message>
    <message>
        <source>{file}: {n} recordings are named {name!r}; give its number</source>
        <translation>{file}: {n} записів мають назву {name!r}; вкажіть номер</translation>
    </message>
    <message>
        <source>{file}: no recording {name!r} (there are: {names})</source>
        <translation>{file}: немає запису {name!r} (є: {names})</translation>
    </message>
    <message>
        <source>{file}: recording {rid} is still being recorded</source>
        <translation>{file}: запис {rid} ще триває</translation>
    </message>
    <message>
        <source>{path}: cannot be written: {reason}</source>
        <translation>{path}: не вдається записати: {reason}</translation>
    </message>
    <message>
        <source>{path}: that is this session&apos;s own file</source>
        <translation>{path}: це власний файл цього сеансу</translation>
    </message>
    <message>
        <source>{path}: another program is recording into it; choose another name</source>
        <translation>{path}: у нього записує інша програма; виберіть іншу назву</translation>
    </message>
    <message>
        <source>{path}: an empty file, not a Gyrosoft session file</source>
        <translation>{path}: порожній файл, а не файл сеансу Gyrosoft</translation>
    </message>
    <message>
        <source>{path}: not a Gyrosoft session file</source>
        <translation>{path}: це не файл сеансу Gyrosoft</translation>
    </message>
    <message>
        <source>{path}: an SQLite file, but not a Gyrosoft session</source>
        <translation>{path}: файл SQLite, але не сеанс Gyrosoft</translation>
    </message>
    <message>
        <source>{path}: cannot be created: {reason}</source>
        <translation>{path}: не вдається створити: {reason}</translation>
    </message>
    <message>
        <source>{file}: no recording {rid}</source>
        <translation>{file}: немає запису {rid}</translation>
    </message>
    <message>
        <source>{file}: the result could not be stored ({reason})</source>
        <translation>{file}: результат не вдалося зберегти ({reason})</translation>
    </message>
    <message>
        <source>the disk is full ({text})</source>
        <extracomment>From version N to N + 1: the statements to run.</extracomment>
        <translation>диск заповнено ({text})</translation>
    </message>
    <message>
        <source>the file can no longer be written ({text})</source>
        <translation>у файл більше не можна записувати ({text})</translation>
    </message>
    <message>
        <source>the disk could not be written: full or failing ({text})</source>
        <translation>не вдалося записати на диск: він заповнений або несправний ({text})</translation>
    </message>
</context>
<context>
    <name>SessionManager</name>
    <message>
        <source>Could not reopen the last session ({0}); working in the scratch session.</source>
        <translation>Не вдалося знову відкрити останній сеанс ({0}); робота в чернетковому сеансі.</translation>
    </message>
    <message>
        <source>Recordings recovered</source>
        <translation>Записи відновлено</translation>
    </message>
    <message>
        <source>{0} recording(s) in {1} were left unfinished when Gyrosoft ended unexpectedly. Everything written up to the last second before that is kept; they are marked “recovered after a crash”.</source>
        <translation>{0} запис(ів) у {1} лишилися незавершеними, коли Gyrosoft несподівано завершився. Усе, що записано до останньої секунди перед цим, збережено; їх позначено «відновлено після збою».</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Відкрити сеанс</translation>
    </message>
    <message>
        <source>Gyrosoft sessions (*.gyro)</source>
        <translation>Сеанси Gyrosoft (*.gyro)</translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>Не вдається відкрити сеанс</translation>
    </message>
    <message>
        <source>Save session as</source>
        <translation>Зберегти сеанс як</translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation>Не вдається зберегти сеанс</translation>
    </message>
    <message>
        <source>Import a table</source>
        <translation>Імпортувати таблицю</translation>
    </message>
    <message>
        <source>Tables (*.txt *.tsv *.csv *.xlsx *.xls);;All files (*)</source>
        <translation>Таблиці (*.txt *.tsv *.csv *.xlsx *.xls);;Усі файли (*)</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Частота дискретизації</translation>
    </message>
    <message>
        <source>{0} does not say how fast it was sampled.
Samples per second per channel:</source>
        <translation>{0} не вказує, з якою частотою його дискретизовано.
Відліків за секунду на канал:</translation>
    </message>
    <message>
        <source>Cannot import</source>
        <translation>Не вдається імпортувати</translation>
    </message>
</context>
<context>
    <name>Settings</name>
    <message>
        <source>{field}: expected a number, got {raw!r}</source>
        <extracomment>ADC input ranges offered in the settings dialog (volts at the ADC input, before the gain).</extracomment>
        <translation>{field}: очікувалося число, отримано {raw!r}</translation>
    </message>
    <message>
        <source>Step must be from 1 to {max:g} ms (got {value}).</source>
        <translation>Крок має бути від 1 до {max:g} мс (отримано {value}).</translation>
    </message>
    <message>
        <source>Points must be a whole number from 1 to {max} (got {value}).</source>
        <translation>Точки мають бути цілим числом від 1 до {max} (отримано {value}).</translation>
    </message>
    <message>
        <source>Step/Points gives a sample period of {period:.3g} µs; the shortest is {min:g} µs ({rate:g} samples/s per channel).</source>
        <translation>Крок/Точки дають період дискретизації {period:.3g} мкс; найменший — {min:g} мкс ({rate:g} відліків/с на канал).</translation>
    </message>
    <message>
        <source>Channels must be from 1 to {max} (got {value}).</source>
        <translation>Каналів має бути від 1 до {max} (отримано {value}).</translation>
    </message>
    <message>
        <source>Gain must be from {min:g} to {max:g} (got {value}).</source>
        <translation>Коефіцієнт підсилення має бути від {min:g} до {max:g} (отримано {value}).</translation>
    </message>
    <message>
        <source>Input range ends must be within ±{max:g} V (got {value}).</source>
        <translation>Межі вхідного діапазону мають бути в межах ±{max:g} В (отримано {value}).</translation>
    </message>
    <message>
        <source>The input range&apos;s upper end ({vmax} V) must be above its lower end ({vmin} V).</source>
        <translation>Верхня межа вхідного діапазону ({vmax} В) має бути вищою за нижню ({vmin} В).</translation>
    </message>
    <message>
        <source>The input range ({vmin} V to {vmax} V) must be at least {min:g} V wide.</source>
        <translation>Вхідний діапазон (від {vmin} В до {vmax} В) має бути завширшки щонайменше {min:g} В.</translation>
    </message>
    <message>
        <source>Recording length must be from 0 (until Stop) to {max:g} s (got {value}).</source>
        <translation>Тривалість запису має бути від 0 (до Стоп) до {max:g} с (отримано {value}).</translation>
    </message>
    <message>
        <source>Recording length {value:g} s is shorter than one sample period ({period:g} s).</source>
        <translation>Тривалість запису {value:g} с коротша за один період дискретизації ({period:g} с).</translation>
    </message>
    <message>
        <source>Cannot read settings file {path}: {reason}; using defaults.</source>
        <translation>Не вдається прочитати файл параметрів {path}: {reason}; використано типові.</translation>
    </message>
    <message>
        <source>Settings file {path} is damaged ({reason}) and cannot be set aside ({why}); using defaults.</source>
        <translation>Файл налаштувань {path} пошкоджено ({reason}), і його не вдається відкласти ({why}); використовуються типові.</translation>
    </message>
    <message>
        <source>Settings file {path} is damaged ({reason}); kept it as {kept}, using defaults.</source>
        <translation>Файл параметрів {path} пошкоджено ({reason}); його збережено як {kept}, використано типові.</translation>
    </message>
    <message>
        <source>Settings not saved to {path}: {reason}.</source>
        <translation>Налаштування не збережено в {path}: {reason}.</translation>
    </message>
    <message>
        <source>Stored acquisition settings are unusable ({reason}); using defaults.</source>
        <translation>Збережені параметри збирання даних непридатні ({reason}); використано типові.</translation>
    </message>
    <message>
        <source>Stored acquisition settings are invalid ({reason}); using defaults.</source>
        <translation>Збережені параметри збирання даних недопустимі ({reason}); використано типові.</translation>
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <source>Acquisition settings</source>
        <translation>Параметри збирання даних</translation>
    </message>
    <message>
        <source>{0:g} … {1:g} V</source>
        <translation>{0:g} … {1:g} В</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Власний</translation>
    </message>
    <message>
        <source>Step, ms:</source>
        <translation>Крок, мс:</translation>
    </message>
    <message>
        <source>Points per step:</source>
        <translation>Точок на крок:</translation>
    </message>
    <message>
        <source>Sampling:</source>
        <translation>Дискретизація:</translation>
    </message>
    <message>
        <source>Channels:</source>
        <translation>Канали:</translation>
    </message>
    <message>
        <source>Gain:</source>
        <translation>Коефіцієнт підсилення:</translation>
    </message>
    <message>
        <source>V</source>
        <translation>В</translation>
    </message>
    <message>
        <source>ADC input range:</source>
        <translation>Вхідний діапазон АЦП:</translation>
    </message>
    <message>
        <source>Recording length, s:</source>
        <translation>Тривалість запису, с:</translation>
    </message>
    <message>
        <source>0 records until Stop. The gain is divided out: values are sensor volts. A replayed file brings its own channels and rate, and plays to its end.</source>
        <translation>0 — запис до Стоп. Підсилення вилучається: значення — це вольти датчика. Відтворюваний файл має власні канали й частоту і грає до кінця.</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Пристрій</translation>
    </message>
    <message>
        <source>Sampling</source>
        <translation>Дискретизація</translation>
    </message>
    <message>
        <source>A replayed file brings its own channels and rate, and plays to its end.</source>
        <extracomment>What a replayed file decides itself (disabled while Replay is chosen).</extracomment>
        <translation>Відтворюваний файл має власні канали й частоту і грає до кінця.</translation>
    </message>
    <message>
        <source>a whole number</source>
        <translation>ціле число</translation>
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
        <translation>Введіть {0}.</translation>
    </message>
    <message>
        <source>As recorded in the file</source>
        <translation>Як записано у файлі</translation>
    </message>
    <message>
        <source>{0} samples/s per channel, one every {1}; {2} samples/s in all</source>
        <translation>{0} відліків/с на канал, один кожні {1}; усього {2} відліків/с</translation>
    </message>
</context>
<context>
    <name>SimulationView</name>
    <message>
        <source>Simulate again</source>
        <translation>Змоделювати знову</translation>
    </message>
    <message>
        <source>Measured and simulated (task 14)</source>
        <translation>Виміряний і змодельований (завдання 14)</translation>
    </message>
    <message>
        <source>time from the first sample, s</source>
        <translation>час від першого відліку, с</translation>
    </message>
    <message>
        <source>signal − mean, V</source>
        <translation>сигнал − середнє, В</translation>
    </message>
    <message>
        <source>Their ACFs</source>
        <translation>Їхні АКФ</translation>
    </message>
    <message>
        <source>lag, s</source>
        <translation>зсув, с</translation>
    </message>
    <message>
        <source>K(τ), V²</source>
        <translation>K(τ), В²</translation>
    </message>
    <message>
        <source>Their PSDs</source>
        <translation>Їхні СГП</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>PSD, V²/Hz</source>
        <translation>СГП, В²/Гц</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>виміряна</translation>
    </message>
    <message>
        <source>simulated</source>
        <translation>змодельований</translation>
    </message>
    <message>
        <source>model (exact)</source>
        <translation>модель (точна)</translation>
    </message>
    <message>
        <source>model (expected Welch)</source>
        <translation>модель (очікувана оцінка Велча)</translation>
    </message>
    <message>
        <source>Shaping filter: no model to shape.</source>
        <translation>Формувальний фільтр: немає моделі для формування.</translation>
    </message>
    <message>
        <source>no dynamics</source>
        <translation>без динаміки</translation>
    </message>
    <message>
        <source>first order</source>
        <translation>першого порядку</translation>
    </message>
    <message>
        <source>second order</source>
        <translation>другого порядку</translation>
    </message>
    <message>
        <source>&lt;b&gt;Shaping filter of {0}: invalid.&lt;/b&gt; {1}</source>
        <translation>&lt;b&gt;Формувальний фільтр {0}: недопустимий.&lt;/b&gt; {1}</translation>
    </message>
    <message>
        <source>no finite-order filter</source>
        <translation>немає фільтра скінченного порядку</translation>
    </message>
    <message>
        <source>&lt;b&gt;Shaping filter of {0}&lt;/b&gt; ({1}; w(t) white noise of unit intensity):&lt;br&gt;{2}</source>
        <translation>&lt;b&gt;Формувальний фільтр {0}&lt;/b&gt; ({1}; w(t) — білий шум одиничної інтенсивності):&lt;br&gt;{2}</translation>
    </message>
    <message>
        <source>{0} samples simulated (seed {1}) by the exact discrete equivalent of the {2} filter; ACF and Welch PSD computed as the measured ones (biased ACF; {3}-sample frames).</source>
        <translation>{0} відліків змодельовано (seed {1}) точним дискретним еквівалентом фільтра {2}; АКФ і СГП Велча обчислено так само, як для виміряних (зміщена АКФ; кадри по {3} відліків).</translation>
    </message>
    <message>
        <source>The first {0} samples of each.</source>
        <translation>Перші {0} відліків кожного.</translation>
    </message>
    <message>
        <source>The first {0} simulated samples (the measured recording is not available).</source>
        <translation>Перші {0} змодельованих відліків (виміряний запис недоступний).</translation>
    </message>
</context>
<context>
    <name>SpectrumView</name>
    <message>
        <source>Power spectral density (task 10)</source>
        <translation>Спектральна густина потужності (завдання 10)</translation>
    </message>
    <message>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <source>PSD, V²/Hz</source>
        <translation>СГП, В²/Гц</translation>
    </message>
    <message>
        <source>ASD, V/√Hz</source>
        <translation>АСГ, В/√Гц</translation>
    </message>
    <message>
        <source>Welch</source>
        <translation>Велч</translation>
    </message>
    <message>
        <source>Periodogram</source>
        <translation>Періодограма</translation>
    </message>
    <message>
        <source>periodogram</source>
        <translation>періодограма</translation>
    </message>
    <message>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <source>live</source>
        <translation>наживо</translation>
    </message>
    <message>
        <source>Amplitude spectral density: the square root of the one-sided PSD, in V/√Hz (for white noise the Allan deviation at τ = 1 s is ASD/√2).</source>
        <translation>Амплітудна спектральна густина: квадратний корінь з однобічної СГП, у В/√Гц (для білого шуму девіація Аллана при τ = 1 с дорівнює АСГ/√2).</translation>
    </message>
    <message>
        <source>One-sided power spectral density in V²/Hz on 0 … fs/2: its integral is the variance (the two-sided density is half of it on −fs/2 … fs/2).</source>
        <translation>Однобічна спектральна густина потужності у В²/Гц на 0 … fs/2: її інтеграл — дисперсія (двобічна густина — її половина на −fs/2 … fs/2).</translation>
    </message>
    <message>
        <source>No spectrum in this result (spectra were not asked for).</source>
        <translation>У цьому результаті немає спектра (спектри не замовляли).</translation>
    </message>
    <message>
        <source>{0}, fitted (expected Welch estimate)</source>
        <translation>{0}, апроксимована (очікувана оцінка Велча)</translation>
    </message>
    <message>
        <source>Welch: {0} frames of {1} samples ({2} window, {3} % overlap) from {4} of {5} samples in {6} gap-free segment(s); ν ≈ {7} degrees of freedom; resolution {8} Hz.</source>
        <translation>Велч: {0} кадрів по {1} відліків (вікно {2}, перекриття {3} %) з {4} з {5} відліків у {6} відрізках без пропусків; ν ≈ {7} ступенів вільності; роздільність {8} Гц.</translation>
    </message>
    <message>
        <source>Periodogram: left out for so long a record (Welch&apos;s stands).</source>
        <translation>Періодограма: пропущено для такого довгого запису (оцінка Велча лишається).</translation>
    </message>
    <message>
        <source>Periodogram: {0} samples, pooled over {1} segment(s).</source>
        <translation>Періодограма: {0} відліків, об&apos;єднано по {1} відрізках.</translation>
    </message>
    <message>
        <source>{0}: area {1} V², variance {2} V², ratio {3}</source>
        <translation>{0}: площа {1} В², дисперсія {2} В², відношення {3}</translation>
    </message>
    <message>
        <source>Parseval check (area = variance): </source>
        <translation>Перевірка Парсеваля (площа = дисперсія): </translation>
    </message>
</context>
<context>
    <name>StatsView</name>
    <message>
        <source>Statistics (tasks 6–8)</source>
        <translation>Статистика (завдання 6–8)</translation>
    </message>
    <message>
        <source>Histogram of the error (task 8)</source>
        <translation>Гістограма похибки (завдання 8)</translation>
    </message>
    <message>
        <source>error (signal − mean), V</source>
        <translation>похибка (сигнал − середнє), В</translation>
    </message>
    <message>
        <source>probability density, 1/V</source>
        <translation>густина ймовірності, 1/В</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>виміряна</translation>
    </message>
    <message>
        <source>normal density</source>
        <translation>нормальна густина</translation>
    </message>
    <message>
        <source>value</source>
        <translation>значення</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Середнє</translation>
    </message>
    <message>
        <source>Standard deviation (N − 1)</source>
        <translation>Середньоквадратичне відхилення (N − 1)</translation>
    </message>
    <message>
        <source>RMS instability (N)</source>
        <translation>СКЗ нестабільності (N)</translation>
    </message>
    <message>
        <source>Minimum</source>
        <translation>Мінімум</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Максимум</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Показник</translation>
    </message>
    <message>
        <source>normal, mean 0, σ = {0} V</source>
        <translation>нормальний, середнє 0, σ = {0} В</translation>
    </message>
    <message>
        <source>All {0} samples of the span, {1} bins.</source>
        <translation>Усі {0} відліків ділянки, {1} інтервалів.</translation>
    </message>
    <message>
        <source>{0} samples from {1} s to {2} s at {3} S/s; {4} lost in gaps; {5} gap-free segment(s), the longest {6} samples.</source>
        <translation>{0} відліків від {1} с до {2} с при {3} відл./с; {4} втрачено в пропусках; {5} відрізків без пропусків, найдовший {6} відліків.</translation>
    </message>
    <message>
        <source>Normality: not tested (fewer than 20 samples).</source>
        <translation>Нормальність: не перевірено (менше за 20 відліків).</translation>
    </message>
    <message>
        <source>not rejected at the {0} % level</source>
        <translation>не відхиляється на рівні {0} %</translation>
    </message>
    <message>
        <source>rejected at the {0} % level</source>
        <translation>відхиляється на рівні {0} %</translation>
    </message>
    <message>
        <source>Normality ({0}): statistic {1}, p = {2}: {3}; skewness {4}, excess kurtosis {5}. The test assumes independent samples: correlated noise and the ADC&apos;s steps make it reject more readily.</source>
        <translation>Нормальність ({0}): статистика {1}, p = {2}: {3}; асиметрія {4}, ексцес {5}. Критерій припускає незалежні відліки: корельований шум і кроки АЦП змушують його відхиляти легше.</translation>
    </message>
    <message>
        <source>g, mg and m/s² need a scale factor: set the channel&apos;s unit to g (Channels…).</source>
        <translation>Для g, mg і м/с² потрібен масштабний коефіцієнт: задайте одиницю каналу g (Канали…).</translation>
    </message>
    <message>
        <source>In g with K = {0} V/g and local g = {1} m/s² (no bias removed).</source>
        <translation>У g з K = {0} В/g і місцевим g = {1} м/с² (зміщення не вилучено).</translation>
    </message>
</context>
<context>
    <name>StatusFields</name>
    <message>
        <source>{0} S/s × {1} ch</source>
        <translation>{0} відл./с × {1} кан.</translation>
    </message>
    <message>
        <source>Recorded: {0}</source>
        <translation>Записано: {0}</translation>
    </message>
    <message>
        <source>Lost: {0}</source>
        <translation>Втрачено: {0}</translation>
    </message>
    <message>
        <source>ch {0}: {1}</source>
        <translation>кан. {0}: {1}</translation>
    </message>
    <message>
        <source>Clipped: {0}</source>
        <translation>Обмежено: {0}</translation>
    </message>
    <message>
        <source>Codes at the ends of the ADC range: lower the gain or widen the range.</source>
        <translation>Коди на краях діапазону АЦП: зменшіть підсилення або розширте діапазон.</translation>
    </message>
    <message>
        <source>Frames {0} · CRC errors {1} · bytes dropped {2} · lines skipped {3}</source>
        <translation>Кадри {0} · помилки CRC {1} · відкинуто байтів {2} · пропущено рядків {3}</translation>
    </message>
    <message>
        <source> · values between codes {0}</source>
        <translation> · значень між кодами {0}</translation>
    </message>
</context>
<context>
    <name>StillSource</name>
    <message>
        <source>The angles of each still segment in order, one a line: h δ
0 0
0 180</source>
        <translation>Кути кожної нерухомої ділянки по черзі, одна на рядок: h δ
0 0
0 180</translation>
    </message>
    <message>
        <source>Find the still segments</source>
        <translation>Знайти нерухомі ділянки</translation>
    </message>
    <message>
        <source>Recording:</source>
        <translation>Запис:</translation>
    </message>
    <message>
        <source>Angles:</source>
        <translation>Кути:</translation>
    </message>
    <message>
        <source>Settle after a change:</source>
        <translation>Усталення після зміни:</translation>
    </message>
</context>
<context>
    <name>TablePanel</name>
    <message>
        <source>Export…</source>
        <translation>Експорт…</translation>
    </message>
    <message>
        <source>Export the table as CSV</source>
        <translation>Експортувати таблицю як CSV</translation>
    </message>
    <message>
        <source>Export table</source>
        <translation>Експортувати таблицю</translation>
    </message>
    <message>
        <source>CSV table (*.csv)</source>
        <translation>Таблиця CSV (*.csv)</translation>
    </message>
    <message>
        <source>Could not write {0}: {1}</source>
        <translation>Не вдалося записати {0}: {1}</translation>
    </message>
</context>
<context>
    <name>TaskRecorder</name>
    <message>
        <source>A recording is being made: stop it first.</source>
        <extracomment>The task&apos;s run ended: the recording made (the window shows it now). It failed or could not start: the sentence why.</extracomment>
        <translation>Іде запис: спочатку зупиніть його.</translation>
    </message>
    <message>
        <source>The recording could not be started (see the window&apos;s message).</source>
        <translation>Запис не вдалося почати (див. повідомлення у вікні).</translation>
    </message>
    <message>
        <source>The task&apos;s recording holds no samples.</source>
        <translation>Запис для завдання не містить відліків.</translation>
    </message>
</context>
</TS>
