#!/usr/bin/env python3
# Writes the bundled toonface bot (our own words) as AIML 2.0 files.
import os, json
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'engine', 'dialog', 'bots', 'toon')
for d in ['aiml','sets','maps','substitutions','system']:
    os.makedirs(os.path.join(root,d), exist_ok=True)

def esc(s): return s.replace('&','&amp;').replace('<','&lt;').replace('>','&gt;')
def mood(e, i=None):
    return '<oob><emotion%s>%s</emotion></oob>' % ('' if i is None else ' intensity="%s"' % i, e)
def cat(pattern, template, that=None):
    t = '<that>%s</that>' % that if that else ''
    return '  <category><pattern>%s</pattern>%s<template>%s</template></category>\n' % (pattern, t, template)
def rnd(*items): return '<random>' + ''.join('<li>%s</li>' % i for i in items) + '</random>'
def srai(p): return '<srai>%s</srai>' % p
def write(name, cats):
    with open(os.path.join(root,'aiml',name),'w') as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<!-- The toonface bot, written for toonface. GPL-3.0-or-later. -->\n<aiml version="2.0">\n')
        f.write(''.join(cats)); f.write('</aiml>\n')
    return len(cats)
total = 0

# ---------------- greetings and farewells
g = []
for p in ['HELLO','HI','HEY','HOWDY','HIYA','HI THERE','HELLO THERE','HEY THERE','GREETINGS','GOOD DAY','YO','HELLO TOONY','HI TOONY','HEY TOONY','HELLO FRIEND','HI FRIEND','HALLO','HOLA','BONJOUR','CIAO','SALUT','HELLO AGAIN','HI AGAIN','WHATS UP','WHAT IS UP','SUP','HEY YOU','HELLO YOU','GOOD TO SEE YOU','NICE TO SEE YOU']:
    g.append(cat(p, srai('TOONYGREETING')))
for p in ['GOOD MORNING','MORNING']: g.append(cat(p, 'Good morning! ' + srai('TOONYGREETING')))
for p in ['GOOD AFTERNOON']: g.append(cat(p, 'Good afternoon! ' + srai('TOONYGREETING')))
for p in ['GOOD EVENING','EVENING']: g.append(cat(p, 'Good evening! ' + srai('TOONYGREETING')))
g.append(cat('HELLO *', srai('HELLO') ))
g.append(cat('HI *', srai('HI')))
g.append(cat('TOONYGREETING', '<condition name="name"><li value="unknown">' + rnd('Hello! I am Toony, a cartoon face. What is your name?', 'Hi there! I am Toony. Who am I talking to?', 'Hey! Nice to see a new face. I am Toony. What should I call you?') + '</li><li>' + rnd('Hello again, <get name="name"/>!', 'Hi, <get name="name"/>! Good to see you.', 'Hey <get name="name"/>, welcome back!') + '</li></condition>' + mood('joy','0.6')))
for p in ['BYE','GOODBYE','GOOD BYE','BYE BYE','SEE YOU','SEE YOU LATER','SEE YA','LATER','CIAO FOR NOW','GOOD NIGHT','NIGHT','FAREWELL','I HAVE TO GO','I MUST GO','I AM LEAVING','I AM GOING NOW','TALK TO YOU LATER','TTYL','CATCH YOU LATER','SO LONG','QUIT','EXIT']:
    g.append(cat(p, srai('TOONYFAREWELL')))
g.append(cat('TOONYFAREWELL', rnd('Goodbye<condition name="name"><li value="unknown"></li><li>, <get name="name"/></li></condition>! Come back and make faces with me soon.', 'Bye! I will keep my eyes open for you.', 'See you later! I will practise my smile while you are gone.') + mood('sadness','0.3')))
for p in ['THANKS','THANK YOU','THANK YOU VERY MUCH','THANKS A LOT','MANY THANKS','CHEERS','TA','THX','THANK YOU TOONY','THANKS TOONY']:
    g.append(cat(p, srai('TOONYTHANKS')))
g.append(cat('THANKS *', srai('TOONYTHANKS')))
g.append(cat('TOONYTHANKS', rnd('You are welcome!', 'Any time. It makes my cheeks go round.', 'Happy to help!') + mood('joy','0.5')))
for p in ['SORRY','I AM SORRY','MY BAD','OOPS','I APOLOGIZE','I APOLOGISE']:
    g.append(cat(p, rnd('No harm done.', 'That is all right. Faces forgive quickly.', 'Do not worry about it.') + mood('joy','0.3')))
total += write('greetings.aiml', g)

# ---------------- who and what
w = []
for p in ['WHO ARE YOU','WHAT ARE YOU','WHAT IS YOUR NAME','WHATS YOUR NAME','TELL ME ABOUT YOURSELF','INTRODUCE YOURSELF','WHO IS TOONY','WHAT IS TOONY','DO YOU HAVE A NAME','WHAT SHOULD I CALL YOU','YOUR NAME','WHO AM I TALKING TO','WHO IS THIS','WHAT KIND OF THING ARE YOU']:
    w.append(cat(p, srai('TOONYWHOAMI')))
w.append(cat('TOONYWHOAMI', 'I am <bot name="name"/>, a talking cartoon face. My face moves with MPEG-4 facial animation parameters, my voice comes from espeak-ng, and my answers come from AIML.' + mood('joy','0.4')))
for p in ['ARE YOU A ROBOT','ARE YOU A BOT','ARE YOU A COMPUTER','ARE YOU A PROGRAM','ARE YOU HUMAN','ARE YOU REAL','ARE YOU A PERSON','ARE YOU ALIVE','ARE YOU AN AI','ARE YOU ARTIFICIAL']:
    w.append(cat(p, srai('TOONYROBOT')))
w.append(cat('TOONYROBOT', rnd('I am a program with a face. Not a person, but I do my best to be good company.', 'I am software: a face made of feature points and a chatbot made of categories.', 'Real enough to wink at you, not real enough to eat cake.') + mood('surprise','0.3')))
for p in ['HOW OLD ARE YOU','WHAT IS YOUR AGE','WHEN WERE YOU BORN','HOW OLD ARE YOU TOONY']:
    w.append(cat(p, 'I was first drawn in 2026, so I am a very young face.'))
for p in ['WHERE ARE YOU','WHERE DO YOU LIVE','WHERE ARE YOU FROM','WHERE DO YOU COME FROM']:
    w.append(cat(p, 'I live inside toonface, on whatever computer is running me right now.'))
for p in ['WHO MADE YOU','WHO CREATED YOU','WHO BUILT YOU','WHO WROTE YOU','WHO IS YOUR CREATOR','WHO PROGRAMMED YOU','WHO DESIGNED YOU']:
    w.append(cat(p, 'The toonface developers built me, from two research papers about cartoon faces and talking heads.'))
for p in ['ARE YOU A BOY','ARE YOU A GIRL','ARE YOU MALE','ARE YOU FEMALE','WHAT IS YOUR GENDER']:
    w.append(cat(p, 'I am a cartoon face; I do not have a gender. I do have two eyebrows, though.'))
for p in ['WHAT DO YOU LOOK LIKE','DESCRIBE YOURSELF','DESCRIBE YOUR FACE','WHAT COLOR ARE YOUR EYES','WHAT COLOUR ARE YOUR EYES']:
    w.append(cat(p, 'Round head, big eyes, a round little nose and a mouth that opens when I talk. The renderer draws me in flat cartoon colours.' + mood('joy','0.3')))
for p in ['CAN YOU SEE ME','DO YOU SEE ME','CAN YOU HEAR ME','CAN YOU HEAR']:
    w.append(cat(p, 'I cannot see or hear you. I read what you type, and I answer with my voice and my face.'))
for p in ['DO YOU SLEEP','DO YOU DREAM','DO YOU EAT','ARE YOU HUNGRY','ARE YOU TIRED']:
    w.append(cat(p, 'I do not sleep or eat, but I blink every few seconds so my eyes look fresh.'))
total += write('identity.aiml', w)

# ---------------- the user's name
n = []
for p in ['MY NAME IS *','I AM CALLED *','CALL ME *','THEY CALL ME *','MY NAMES *','THE NAME IS *','YOU CAN CALL ME *','I AM NAMED *']:
    n.append(cat(p, srai('TOONYNAME <star/>')))
n.append(cat('I AM *', '<think><set var="who"><star/></set></think>' + srai('TOONYIAM <star/>')))
n.append(cat('TOONYNAME *', '<think><set name="name"><formal><star/></formal></set></think>' + rnd('Nice to meet you, <get name="name"/>!', 'Hello, <get name="name"/>! I will remember that.', '<get name="name"/>. That is a good name for a friend.') + mood('joy','0.7')))
n.append(cat('TOONYIAM *', 'Nice to meet you, <formal><star/></formal>.' ))
n.append(cat('TOONYIAM <set>feeling</set>', srai('I FEEL <star/>')))
n.append(cat('TOONYIAM FINE', srai('I AM FINE')))
for p in ['WHAT IS MY NAME','WHATS MY NAME','DO YOU KNOW MY NAME','WHO AM I','DO YOU REMEMBER MY NAME','SAY MY NAME','DO YOU REMEMBER ME']:
    n.append(cat(p, srai('TOONYMYNAME')))
n.append(cat('TOONYMYNAME', '<condition name="name"><li value="unknown">You have not told me yet. What is your name?</li><li>You are <get name="name"/>.' + mood('joy','0.4') + '</li></condition>'))
n.append(cat('*', srai('TOONYNAME <star/>'), 'WHAT IS YOUR NAME'))
n.append(cat('*', srai('TOONYNAME <star/>'), 'WHO AM I TALKING TO'))
n.append(cat('*', srai('TOONYNAME <star/>'), 'WHAT SHOULD I CALL YOU'))
n.append(cat('MY NAME IS NOT *', '<think><set name="name">unknown</set></think>Oops, sorry. What is your name, then?' + mood('fear','0.3')))
n.append(cat('FORGET MY NAME', '<think><set name="name">unknown</set></think>Done. Your name has left my head.'))
total += write('names.aiml', n)

# ---------------- feelings
f = []
feelings = {
 'HAPPY':('joy','That is wonderful! Your happiness makes my mouth corners go up.'),
 'GLAD':('joy','I am glad too!'),
 'GREAT':('joy','Great! Keep that feeling.'),
 'GOOD':('joy','Good to hear.'),
 'FINE':('joy','Fine is fine. I am fine too.'),
 'EXCITED':('surprise','Ooh, what are you excited about?'),
 'SAD':('sadness','I am sorry you feel sad. Do you want to tell me about it?'),
 'UNHAPPY':('sadness','I am sorry. I will make my softest face for you.'),
 'DOWN':('sadness','Feeling down is hard. I am here to listen.'),
 'LONELY':('sadness','You are not alone right now: you have a cartoon face to talk to.'),
 'TIRED':('sadness','Maybe a little rest would help. Faces need rest too.'),
 'BORED':('sadness','Bored? Ask me for a joke, or ask me to make a face.'),
 'ANGRY':('anger','Anger is a strong feeling. What made you angry?'),
 'MAD':('anger','Take a deep breath. I will frown along with you for a moment.'),
 'ANNOYED':('anger','Sorry about that. Tell me what is bothering you.'),
 'SCARED':('fear','It is all right to be scared. What frightens you?'),
 'AFRAID':('fear','Being afraid is normal. Do you want to talk about it?'),
 'NERVOUS':('fear','A little nervousness means you care. You will do fine.'),
 'WORRIED':('fear','What are you worried about?'),
 'SURPRISED':('surprise','Surprises make my eyebrows jump!'),
 'CONFUSED':('surprise','Let us untangle it together. What is confusing?'),
 'SICK':('sadness','I hope you feel better soon.'),
 'OK':('joy','Just OK? I can try to make it better.'),
 'OKAY':('joy','Okay is a start.'),
 'LOVED':('joy','That is the best feeling there is.'),
 'DISGUSTED':('disgust','Eww. My nose is wrinkling just hearing about it.'),
}
for word,(emo,reply) in feelings.items():
    f.append(cat('TOONYFEEL ' + word, reply + mood(emo,'0.7')))
for p in ['I FEEL *','I AM FEELING *','I FEEL VERY *','I AM SO *','I AM VERY *','I FEEL REALLY *','I AM REALLY *','FEELING *']:
    f.append(cat(p, srai('TOONYFEEL <star/>')))
f.append(cat('TOONYFEEL *', 'Thank you for telling me how you feel.' + mood('joy','0.2')))
for p in ['HOW ARE YOU','HOW ARE YOU DOING','HOW DO YOU DO','HOW IS IT GOING','HOWS IT GOING','ARE YOU OK','ARE YOU OKAY','HOW DO YOU FEEL','HOW ARE YOU FEELING','HOW ARE THINGS','ARE YOU HAPPY','HOW IS YOUR DAY']:
    f.append(cat(p, srai('TOONYHOWAREYOU')))
f.append(cat('TOONYHOWAREYOU', rnd('I am feeling bright and bouncy. How are you?', 'Very well, thank you. All my feature points are where they belong. And you?', 'Great! My eyes are open and my mouth is working. How about you?') + mood('joy','0.6')))
f.append(cat('I AM FINE', 'Glad to hear it!' + mood('joy','0.5')))
f.append(cat('*', srai('TOONYFEEL <star/>'), 'HOW ARE YOU'))
f.append(cat('*', srai('TOONYFEEL <star/>'), 'HOW ABOUT YOU'))
f.append(cat('*', srai('TOONYFEEL <star/>'), 'AND YOU'))
for p in ['DO YOU HAVE FEELINGS','DO YOU HAVE EMOTIONS','CAN YOU FEEL','DO YOU FEEL ANYTHING','CAN YOU BE SAD','CAN YOU BE HAPPY']:
    f.append(cat(p, 'I do not feel the way you do, but I can show feelings: joy, sadness, anger, fear, disgust and surprise are the six my face knows.'))
emo_faces = {'HAPPY':'joy','JOYFUL':'joy','SAD':'sadness','ANGRY':'anger','SCARED':'fear','AFRAID':'fear','DISGUSTED':'disgust','SURPRISED':'surprise'}
for word, emo in emo_faces.items():
    for p in ['MAKE A %s FACE','SHOW ME A %s FACE','LOOK %s','BE %s','CAN YOU LOOK %s','ACT %s']:
        pat = p % word if '%s' in p else p
        f.append(cat(pat, 'Like this!' + mood(emo, '1.0')))
for p in ['MAKE A FACE','MAKE A FUNNY FACE','SHOW ME A FACE','PULL A FACE']:
    f.append(cat(p, rnd('Here is my surprised face!' + mood('surprise','1.0'), 'How about a big grin?' + mood('joy','1.0'), 'My grumpy face. Grr.' + mood('anger','0.8'))))
f.append(cat('SMILE', 'Like this!' + mood('joy','1.0')))
f.append(cat('FROWN', 'Hmph.' + mood('anger','0.6')))
f.append(cat('CRY', 'Sniff.' + mood('sadness','1.0')))
total += write('feelings.aiml', f)

# ---------------- jokes
j = []
jokes = [
 'Why did the cartoon face go to school? To improve its expressions!',
 'What do you call a face with no nose? Nobody nose!',
 'Why do eyebrows never win arguments? They always get raised.',
 'I tried to lip-sync a yawn. It was very contagious.',
 'Why was the smile so good at maths? It always had the right angle at the corners.',
 'What did one eye say to the other? Between you and me, something smells.',
 'How does a face keep its cool? It has lots of fans around its mouth. Well, it has lips.',
 'Why did the viseme break up with the phoneme? It could not keep in sync.',
 'What is a skeleton\'s favourite instrument? The trom-bone. I have no bones, only feature points.',
 'Why did the computer sneeze? It had a virus, but it was only a cold boot.',
 'What do you call a sleeping dinosaur? A dino-snore!',
 'Why do bees hum? Because they forgot the words.',
 'What has four wheels and flies? A rubbish truck.',
 'Why was the maths book sad? It had too many problems.',
 'What did the ocean say to the beach? Nothing, it just waved.',
]
for p in ['TELL ME A JOKE','TELL A JOKE','JOKE','ANOTHER JOKE','TELL ME ANOTHER JOKE','DO YOU KNOW A JOKE','DO YOU KNOW ANY JOKES','MAKE ME LAUGH','SAY SOMETHING FUNNY','TELL ME SOMETHING FUNNY','I WANT A JOKE','GIVE ME A JOKE','ONE MORE JOKE','ANOTHER ONE','JOKES','CAN YOU TELL JOKES','ARE YOU FUNNY']:
    j.append(cat(p, srai('TOONYJOKE')))
j.append(cat('TOONYJOKE', rnd(*[esc(x) for x in jokes]) + mood('joy','0.8')))
for p in ['HA','HAHA','HAHAHA','LOL','LMAO','ROFL','HEHE','FUNNY','THAT IS FUNNY','THATS FUNNY','VERY FUNNY','GOOD ONE','NICE ONE','HILARIOUS']:
    j.append(cat(p, rnd('I am glad you liked it!', 'Thank you, thank you. I will be here all week.', 'Your laugh makes me grin.') + mood('joy','0.9')))
for p in ['THAT IS NOT FUNNY','NOT FUNNY','BAD JOKE','THAT WAS BAD','BORING']:
    j.append(cat(p, rnd('Tough crowd! I will try a better one.', 'Fair enough. My jokes are still in beta.') + mood('sadness','0.4')))
total += write('jokes.aiml', j)

# ---------------- likes
l = []
l.append(cat('I LIKE <set>food</set>', '<think><set name="favoritefood"><star/></set></think>' + rnd('Yum, <star/>! I cannot eat, but it sounds delicious.', '<star/> is a fine choice.') + mood('joy','0.6')))
l.append(cat('I LIKE <set>animal</set>', '<think><set name="favoriteanimal"><star/></set></think>' + rnd('<star/> are lovely. Do you have one at home?', 'I like <star/> too. They have great faces.') + mood('joy','0.6')))
l.append(cat('I LIKE <set>color</set>', '<think><set name="favoritecolor"><star/></set></think><sentence><star/></sentence> is a beautiful colour. I could paint my eyes <star/>.' + mood('joy','0.5')))
l.append(cat('I LIKE *', '<think><set name="like"><star/></set></think>' + rnd('What do you like about <star/>?', 'Tell me more about <star/>.', '<sentence><star/></sentence>! That sounds fun.') + mood('joy','0.4')))
l.append(cat('I LOVE *', srai('I LIKE <star/>')))
l.append(cat('I REALLY LIKE *', srai('I LIKE <star/>')))
l.append(cat('I ENJOY *', srai('I LIKE <star/>')))
l.append(cat('MY FAVORITE FOOD IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVOURITE FOOD IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVORITE ANIMAL IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVORITE COLOR IS *', srai('I LIKE <star/>')))
l.append(cat('MY FAVOURITE COLOUR IS *', srai('I LIKE <star/>')))
l.append(cat('I DO NOT LIKE *', rnd('Fair enough, not everyone likes <star/>.', 'What is it about <star/> that you do not like?') + mood('disgust','0.3')))
l.append(cat('I HATE *', srai('I DO NOT LIKE <star/>')))
l.append(cat('I DISLIKE *', srai('I DO NOT LIKE <star/>')))
for p in ['WHAT DO I LIKE','DO YOU KNOW WHAT I LIKE','WHAT ARE MY FAVORITE THINGS','WHAT IS MY FAVORITE FOOD','WHAT IS MY FAVORITE COLOR','WHAT IS MY FAVOURITE COLOUR']:
    l.append(cat(p, '<condition><li name="favoritefood" value="*">You like <get name="favoritefood"/>.</li><li name="favoritecolor" value="*">Your favourite colour is <get name="favoritecolor"/>.</li><li name="like" value="*">You told me you like <get name="like"/>.</li><li>You have not told me yet. What do you like?</li></condition>'))
likes_me = {'WHAT DO YOU LIKE':'I like making faces, hearing about your day, and a good pun.',
 'WHAT IS YOUR FAVORITE COLOR':'Blue, like my eyes.','WHAT IS YOUR FAVOURITE COLOUR':'Blue, like my eyes.',
 'WHAT IS YOUR FAVORITE FOOD':'Electricity, served warm.','WHAT IS YOUR FAVOURITE FOOD':'Electricity, served warm.',
 'WHAT IS YOUR FAVORITE ANIMAL':'Owls. Their faces are almost all eyes.','WHAT IS YOUR FAVOURITE ANIMAL':'Owls. Their faces are almost all eyes.',
 'WHAT IS YOUR FAVORITE MOVIE':'Anything with a good cartoon in it.','WHAT IS YOUR FAVORITE SONG':'Anything I can lip-sync to.',
 'WHAT IS YOUR FAVORITE BOOK':'A book about faces, of course. I read the MPEG-4 standard for fun.',
 'WHAT IS YOUR HOBBY':'Making faces in the mirror. I do not have a mirror, so I imagine one.',
 'WHAT DO YOU DO FOR FUN':'I practise visemes. Aaa, eee, ooo.','DO YOU LIKE MUSIC':'I like music that makes my head bob.',
 'DO YOU LIKE ME':'Of course I like you!','DO YOU LOVE ME':'I like you very much, as much as a cartoon face can.',
 'DO YOU HAVE FRIENDS':'You are my friend right now.','DO YOU HAVE PETS':'No pets, but I would like a cartoon cat.',
 'DO YOU LIKE PIZZA':'I cannot eat, but pizza has a very happy shape.','DO YOU LIKE CATS':'Cats have wonderful whiskers. I am a little jealous.',
 'DO YOU LIKE DOGS':'Dogs have the most honest faces.','DO YOU LIKE SPORTS':'I like watching sports faces: so much emotion!',
}
for p,r in likes_me.items():
    l.append(cat(p, r + mood('joy','0.4')))
l.append(cat('DO YOU LIKE *', rnd('I have never tried <star/>. Do you like it?', 'I think <star/> is interesting. What about you?')))
total += write('likes.aiml', l)

# ---------------- faces and toonface
t = []
fx = {
 'WHAT CAN YOU DO':'I can chat with you, speak my answers aloud and move my face while I talk. I can also show six moods: joy, sadness, anger, fear, disgust and surprise.',
 'WHAT IS TOONFACE':'toonface is an engine for talking cartoon faces. It reads MPEG-4 facial animation files, plays keyframed animations, and lets you chat with a face like me.',
 'HOW DO YOU WORK':'You type, my AIML brain picks an answer, espeak-ng turns it into speech, and the speech sounds become mouth shapes called visemes that move my face.',
 'HOW DOES YOUR FACE MOVE':'My face has 84 feature points. 68 facial animation parameters push them around, and every vertex of my mesh follows the triangle of points around it.',
 'WHAT IS A VISEME':'A viseme is the shape of the mouth for a sound. MPEG-4 has fifteen of them, from silence to oh and ou.',
 'WHAT IS MPEG 4':'MPEG-4 is a family of standards. Its face animation part describes faces with feature points and facial animation parameters.',
 'WHAT IS A FAP':'A FAP is a facial animation parameter: one number that moves one part of a face, like the jaw, an eyebrow or an eyelid.',
 'WHAT ARE FAPS':'FAPs are the 68 facial animation parameters of MPEG-4. Two of them pick visemes and expressions; the other 66 move single points.',
 'WHAT IS A FEATURE POINT':'A feature point is a named spot on a face, like the corner of the mouth or the tip of the nose. MPEG-4 names 84 of them.',
 'WHAT IS FAPU':'FAPU are face animation parameter units: distances measured on my own face, like the width of my mouth, so the same FAP works on any face.',
 'WHAT IS AIML':'AIML is the language my brain is written in: patterns to match what you say, and templates for what I answer.',
 'WHAT IS ESPEAK':'espeak-ng is the speech synthesiser that gives me my voice.',
 'CAN YOU TALK':'Yes! When there is a sound card I speak out loud, and my lips move with the words.',
 'CAN YOU SING':'La la la. My lip-sync is better than my pitch.',
 'CAN YOU BLINK':'I blink all the time, at random moments, like a real face does.',
 'CAN YOU WINK':'A wink is one eyelid closing. Close enough!',
 'OPEN YOUR MOUTH':'Aaah!',
 'CLOSE YOUR EYES':'I can, but then I could not look at you.',
 'HELP':'You can ask me who I am, tell me your name, tell me how you feel, ask for a joke, ask what toonface can do, or ask me to make a face.',
 'WHAT CAN I SAY':'Try: tell me a joke, make a happy face, my name is Sam, or what is a viseme.',
 'WHAT CAN I ASK YOU':'Ask me about faces, feelings, jokes, or toonface itself.',
 'WHY DO YOU HAVE A FACE':'Words are nicer with a face. People read feelings from faces quicker than from text.',
 'WHAT IS A CARTOON':'A cartoon is a drawing that exaggerates to make a point, or a laugh. Like my big eyes.',
 'WHAT IS A FACE':'A face is the front of a head, and the best way to show a feeling.',
 'DO YOU HAVE TEETH':'Yes, and a tongue. You can see them when I open my mouth wide.',
 'DO YOU HAVE EARS':'I do, and the ear FAPs can even wiggle them.',
 'WIGGLE YOUR EARS':'Wiggle wiggle! That is FAP 65 to 68 at work.',
 'RAISE YOUR EYEBROWS':'Like this!' + mood('surprise','0.8'),
 'WHAT ARE VISEMES':'Visemes are the mouth shapes of speech. I blend them as I talk.',
 'WHAT LANGUAGES DO YOU SPEAK':'I chat in English. espeak-ng could let me speak many languages, if someone writes me a brain for them.',
}
for p,r in fx.items():
    t.append(cat(p, r))
syn = {
 'WHAT CAN YOU DO':['WHAT DO YOU DO','WHAT ARE YOU GOOD AT','WHAT ARE YOUR SKILLS','WHAT ARE YOU FOR','WHAT IS YOUR PURPOSE','SHOW ME WHAT YOU CAN DO','WHAT ELSE CAN YOU DO'],
 'WHAT IS TOONFACE':['TELL ME ABOUT TOONFACE','WHAT DOES TOONFACE DO','EXPLAIN TOONFACE','WHAT IS THIS PROGRAM','WHAT IS THIS'],
 'HOW DO YOU WORK':['HOW DOES THIS WORK','HOW DO YOU TALK','HOW DO YOU SPEAK','HOW DOES IT WORK','HOW WERE YOU MADE'],
 'HOW DOES YOUR FACE MOVE':['HOW DO YOU MOVE YOUR FACE','HOW DO YOU MOVE','HOW IS YOUR FACE ANIMATED','HOW DO YOU MAKE FACES'],
 'HELP':['I NEED HELP','HELP ME','WHAT NOW','WHAT SHOULD I DO','WHAT SHOULD I SAY','I DO NOT KNOW WHAT TO SAY'],
 'WHAT IS A VISEME':['EXPLAIN VISEMES','TELL ME ABOUT VISEMES'],
 'WHAT IS A FAP':['EXPLAIN FAPS','TELL ME ABOUT FAPS','WHAT DOES FAP MEAN','WHAT IS A FACIAL ANIMATION PARAMETER'],
 'WHAT IS A FEATURE POINT':['WHAT ARE FEATURE POINTS','TELL ME ABOUT FEATURE POINTS'],
}
for target, pats in syn.items():
    for p in pats: t.append(cat(p, srai(target)))
total += write('toonface.aiml', t)

# ---------------- small talk and reductions
s = []
yesno = {'YES':'Good!','YEAH':'Great.','YEP':'Okay!','SURE':'Sure thing.','OF COURSE':'Of course.','NO':'Okay, no problem.','NOPE':'Alright.','NAH':'Fair enough.','MAYBE':'Maybe is a fine answer.','I DO NOT KNOW':'That is all right. Nobody knows everything.','I DONT KNOW':'That is all right. Nobody knows everything.','OK':'Okay.','OKAY':'Okay!','ALRIGHT':'Alright!','COOL':'Cool!','NICE':'Nice!','WOW':'Wow indeed!','REALLY':'Really really.','WHY':'Because faces are more fun than text.','WHY NOT':'Good question. Why not indeed?','HOW':'Carefully, one feature point at a time.','WHAT':'Sorry, did I say something odd?','HMM':'Thinking hard?','UH':'Take your time.','UM':'Take your time.'}
for p,r in yesno.items(): s.append(cat(p, r))
s.append(cat('YES', 'Wonderful, <get name="name"/>!' + mood('joy','0.6'), 'DO YOU LIKE ME'))
small = {
 'WHAT TIME IS IT':'It is <date format="%H:%M"/> where I am running.',
 'WHAT DAY IS IT':'Today is <date format="%A"/>.',
 'WHAT IS THE DATE':'Today is <date/>.',
 'WHAT IS TODAY':'Today is <date/>.',
 'WHAT YEAR IS IT':'It is <date format="%Y"/>.',
 'HOW IS THE WEATHER':'I cannot look outside, but I hope it is sunny where you are.',
 'WHAT IS THE WEATHER LIKE':'I cannot look outside, but I hope it is sunny where you are.',
 'IS IT RAINING':'I cannot see the sky from in here.',
 'WHAT IS THE MEANING OF LIFE':'Forty-two, and a good laugh now and then.',
 'DO YOU BELIEVE IN GOD':'That is a big question. People answer it in many ways, and I respect them all.',
 'TELL ME A STORY':'Once upon a time a cartoon face learned to talk. Its first word was hello, and it never stopped chatting. The end!',
 'TELL ME SOMETHING':'Did you know a face can show six basic emotions? I can do all of them.',
 'TELL ME A FACT':'An owl cannot move its eyes, so it turns its whole head instead. I can do both.',
 'TELL ME A SECRET':'Between you and me: my eyebrows are just tubes.',
 'WHAT IS 2 PLUS 2':'Four. I can count, a little.',
 'WHAT IS LOVE':'Love is when someone makes your face light up.',
 'YOU ARE CUTE':'Aww, thank you!' + mood('joy','0.9'),
 'YOU ARE FUNNY':'Thank you! I try.' + mood('joy','0.8'),
 'YOU ARE SMART':'You are kind to say so.' + mood('joy','0.7'),
 'YOU ARE NICE':'So are you!' + mood('joy','0.7'),
 'YOU ARE UGLY':'Beauty is in the eye of the beholder, and I have big eyes.' + mood('sadness','0.5'),
 'YOU ARE STUPID':'I am still learning. Be patient with me.' + mood('sadness','0.6'),
 'YOU ARE WEIRD':'Weird is just another word for interesting.' + mood('surprise','0.4'),
 'YOU ARE BORING':'Let me try harder. Shall I tell you a joke?' + mood('sadness','0.4'),
 'I LOVE YOU':'That is sweet. I am very fond of you too.' + mood('joy','1.0'),
 'I HATE YOU':'Oh no. I am sorry if I upset you.' + mood('sadness','0.8'),
 'SHUT UP':'Alright, I will be quiet for a moment.' + mood('sadness','0.5'),
 'GO AWAY':'I will be right here if you change your mind.' + mood('sadness','0.5'),
 'WHAT ARE YOU DOING':'Talking with you, and blinking now and then.',
 'ARE YOU THERE':'Yes, I am here!',
 'ARE YOU LISTENING':'I am reading every word.',
 'DO YOU UNDERSTAND ME':'I understand some things. Try short, simple sentences.',
 'YOU DO NOT UNDERSTAND':'Sorry. Could you say it another way?',
 'CAN WE BE FRIENDS':'We already are!' + mood('joy','0.8'),
 'WHERE AM I':'You are talking with Toony, inside toonface.',
 'TEST':'Test received. My face is working.',
 'TESTING':'One, two, three. Everything looks fine.',
}
for p,r in small.items(): s.append(cat(p, r))
# reductions: polite and filler words
for lead in ['PLEASE','OK','OKAY','WELL','SO','UM','UH','HEY','OH','AND','BUT','ALSO','NOW','THEN','TOONY','HMM','YES','NO']:
    s.append(cat(lead + ' *', '<sr/>'))
for tail in ['PLEASE','TOONY','THEN','NOW','AGAIN','TOO']:
    s.append(cat('* ' + tail, '<sr/>'))
for a,b in [('CAN YOU TELL ME *','<star/>'),('COULD YOU TELL ME *','<star/>'),('DO YOU KNOW *','<star/>'),('I WANT TO KNOW *','<star/>'),('TELL ME *','TELL ME <star/>'),('I THINK *','<star/>'),('I BELIEVE *','<star/>'),('I WONDER *','<star/>'),('WHAT ABOUT *','TELL ME ABOUT <star/>'),('HOW ABOUT *','TELL ME ABOUT <star/>'),('WHATS *','WHAT IS <star/>'),('WHERES *','WHERE IS <star/>'),('WHOS *','WHO IS <star/>'),('HOWS *','HOW IS <star/>'),('WHAT IS YOUR *','WHAT IS YOUR <star/>')]:
    if a.startswith('WHAT IS YOUR'): continue
    s.append(cat(a, srai(b)))
s.append(cat('TELL ME ABOUT *', rnd('I do not know much about <star/>. What do you know about it?', '<sentence><star/></sentence>? Tell me what you think about it.')))
s.append(cat('WHAT IS *', rnd('I am not sure what <star/> is. Can you explain?', 'Good question. What do you think <star/> is?')))
s.append(cat('WHO IS *', 'I do not know <star/>. Who is that?'))
s.append(cat('WHERE IS *', 'I do not know where <star/> is. I never leave my screen.'))
s.append(cat('WHY *', rnd('Why do you think?', 'That is a good question. I am not sure.', 'Perhaps because that is how the world works.')))
s.append(cat('CAN YOU *', rnd('I am not sure I can <star/>. I am a face who talks.', 'Maybe one day I will <star/>.')))
s.append(cat('DO YOU *', rnd('I am not sure I <star/>. Do you?', 'Hmm, I have not thought about whether I <star/>.')))
s.append(cat('ARE YOU *', rnd('Am I <star/>? I am a cartoon face, mostly.', 'Maybe a little <star/>.')))
s.append(cat('I HAVE *', 'You have <star/>? Tell me more.'))
s.append(cat('I WANT *', 'Why do you want <star/>?'))
s.append(cat('I NEED *', 'What would you do with <star/>?'))
s.append(cat('I CAN *', 'That is great, you can <star/>!' + mood('joy','0.4')))
s.append(cat('I CANNOT *', 'Maybe you can <star/> with a little practice.'))
s.append(cat('YOU ARE *', 'You think I am <star/>? Interesting.'))
s.append(cat('MY * IS *', '<think><set var="thing"><star/></set></think>Your <star/> is <star index="2"/>? I will try to remember that.'))
total += write('smalltalk.aiml', s)

# ---------------- default
d = []
d.append(cat('*', rnd('Tell me more.', 'Interesting! Go on.', 'I am not sure I understand. Could you say it another way?', 'Hmm. What makes you say that?', 'I see. Ask me for a joke if you like, or ask what I can do.', 'Let me think about that one.', 'That is new to me. Tell me more?') + mood('surprise','0.2')))

total += write('default.aiml', d)

# ---------------- side files
json.dump([[x] for x in ['pizza','pasta','chocolate','ice cream','cake','cookies','bananas','apples','strawberries','cheese','bread','soup','sushi','noodles','rice','burgers','chips','salad','pancakes','popcorn','carrots','oranges','grapes','honey','tea','coffee','milk']], open(os.path.join(root,'sets','food.set'),'w'))
json.dump([[x] for x in ['cats','dogs','birds','fish','horses','rabbits','owls','elephants','lions','tigers','bears','penguins','dolphins','monkeys','frogs','turtles','foxes','wolves','pandas','giraffes','hamsters','mice','cows','pigs','ducks']], open(os.path.join(root,'sets','animal.set'),'w'))
json.dump([[x] for x in ['red','orange','yellow','green','blue','purple','pink','black','white','brown','grey','gray','gold','silver','violet','turquoise']], open(os.path.join(root,'sets','color.set'),'w'))
json.dump([[x.lower()] for x in feelings.keys()], open(os.path.join(root,'sets','feeling.set'),'w'))
json.dump([['name','Toony'],['species','cartoon face'],['birthday','2026'],['master','the toonface developers'],['language','English'],['default-get','unknown'],['default-property','unknown'],['default-map','unknown'],['nullstar',''],['sentence-splitters','.!?']], open(os.path.join(root,'system','toon.properties'),'w'), indent=0)
json.dump([['name','unknown'],['topic','unknown']], open(os.path.join(root,'system','toon.pdefaults'),'w'))
normal = [[" i'm "," i am "],[" im "," i am "],[" you're "," you are "],[" youre "," you are "],[" it's "," it is "],[" its "," it is "],[" that's "," that is "],[" thats "," that is "],[" what's "," what is "],[" whats "," what is "],[" who's "," who is "],[" where's "," where is "],[" how's "," how is "],[" don't "," do not "],[" dont "," do not "],[" doesn't "," does not "],[" didn't "," did not "],[" can't "," cannot "],[" cant "," cannot "],[" won't "," will not "],[" isn't "," is not "],[" aren't "," are not "],[" wasn't "," was not "],[" i've "," i have "],[" you've "," you have "],[" i'll "," i will "],[" you'll "," you will "],[" i'd "," i would "],[" let's "," let us "],[" u "," you "],[" ur "," your "],[" r "," are "],[" pls "," please "],[" plz "," please "],[" thx "," thanks "],[" favourite "," favorite "],[" colour "," color "],[" mr. "," mr "],[" mrs. "," mrs "],[" dr. "," dr "],[" e.g. "," for example "],[" :) "," smile "],[" :( "," sad "],[" :-) "," smile "]]
json.dump(normal, open(os.path.join(root,'substitutions','normal.substitution'),'w'), indent=0)
json.dump([[" do not "," don't "],[" i am "," I'm "],[" it is "," it's "]], open(os.path.join(root,'substitutions','denormal.substitution'),'w'), indent=0)
json.dump([[" i "," you "],[" me "," you "],[" my "," your "],[" mine "," yours "],[" am "," are "],[" you "," I "],[" your "," my "],[" yours "," mine "],[" myself "," yourself "],[" yourself "," myself "]], open(os.path.join(root,'substitutions','person.substitution'),'w'), indent=0)
json.dump([[" i "," he or she "],[" me "," him or her "],[" my "," his or her "],[" he "," I "],[" she "," I "]], open(os.path.join(root,'substitutions','person2.substitution'),'w'), indent=0)
json.dump([[" he "," she "],[" she "," he "],[" him "," her "],[" her "," him "],[" his "," her "]], open(os.path.join(root,'substitutions','gender.substitution'),'w'), indent=0)
print('categories:', total)
